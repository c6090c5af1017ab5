# postfx::core — backend-neutral: formats, images, effects, the chain, and the
# shader compiler (glslang → SPIR-V). It never sees a GL or Vulkan header;
# tests/core_isolation checks that by listing every header core's sources pull in.

# The compiler is an object library so that the build-time shader tool
# (shaders_src/) and the runtime library share one compiler path.
add_library(postfx_compiler_objects OBJECT
  src/error.cpp
)
target_include_directories(postfx_compiler_objects PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
target_link_libraries(postfx_compiler_objects PUBLIC nlohmann_json::nlohmann_json)
postfx_warnings(postfx_compiler_objects)

add_library(postfx_core STATIC
  src/format.cpp
  src/color.cpp
  src/image.cpp
)
add_library(postfx::core ALIAS postfx_core)
target_link_libraries(postfx_core PUBLIC postfx_compiler_objects)
target_include_directories(postfx_core PUBLIC
  $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>)
postfx_warnings(postfx_core)
