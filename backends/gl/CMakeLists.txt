# postfx::gl — the OpenGL 4.5 core backend of postfx::Device.
# GL entry points come from the host's getProcAddress (no libGL link, no
# OSMesa: the headless context is postfx::gl_osmesa in support/); SPIRV-Cross
# reflects the shared SPIR-V and, on the GLSL path, turns it into GLSL 450.
add_library(postfx_gl STATIC
  src/gl_functions.cpp
  src/gl_device.cpp
  src/gl_debug.cpp
  src/gl_textures.cpp
  src/gl_spirv.cpp
  src/gl_programs.cpp
  src/gl_passes.cpp
  src/gl_state_guard.cpp
)
add_library(postfx::gl ALIAS postfx_gl)
target_include_directories(postfx_gl
  PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:include>
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/src ${POSTFX_GLCOREARB_DIR})
target_link_libraries(postfx_gl
  PUBLIC postfx::core
  PRIVATE spirv-cross-glsl spirv-cross-core)
postfx_warnings(postfx_gl)
