# postfx::core — backend-neutral: formats, images, effect descriptions, the
# registry, the chain, and the shader compiler (glslang → SPIR-V). It never
# sees a GL or Vulkan header; the test core_isolation lists every header that
# core's sources pull in and fails on any graphics-API header.
#
# Two include folders:
#   include/   the host API (chain, registry, device, plan, params, error,
#              format, image, colour, the null device and the checks a Device
#              implementation shares): installed, what postfx::core exports;
#   internal/  the compiler, the shader cache, file stamps, effect
#              descriptions and compiled/linked passes, generators, the
#              registry's internals: never installed; the core's own sources,
#              the build-time shader tool and the tests reach it through
#              postfx::core_internal.

# Everything but the embedded built-in effects, compiled once
# (cmake/LibraryVariants.cmake). The build-time shader tool (shaders_src/)
# links the static postfx_core_base made of these objects, so built-ins and
# user effects go through one compiler path.
add_library(postfx_core_base_objects OBJECT
  src/error.cpp
  src/format.cpp
  src/color.cpp
  src/image.cpp
  src/params.cpp
  src/compiler/glslang_compile.cpp
  src/compiler/compile_log.cpp
  src/compiler/spirv_tools.cpp src/compiler/unroll_bound.cpp
  src/compiler/spirv_reflect.cpp
  src/effects/json_locations.cpp
  src/effects/effect_description.cpp src/effects/param_description.cpp src/effects/path_confinement.cpp
  src/effects/effect_json.cpp
  src/effects/effect_link.cpp
  src/effects/define_rules.cpp
  src/effects/generators.cpp
  src/effects/color_lut.cpp
  src/effects/cube_lut.cpp
  src/effects/lut_strip.cpp
  src/effects/noise_maps.cpp
  src/effects/smaa_area.cpp src/effects/smaa_search.cpp
  src/effects/param_order.cpp
  src/effects/resource_description.cpp
  src/effects/registry.cpp
  src/effects/shader_cache.cpp
  src/effects/shader_cache_file.cpp
  src/effects/file_stamp.cpp
  src/chain/chain.cpp
  src/plan/effect_state.cpp
  src/plan/fusion.cpp
  src/plan/variants.cpp
  src/plan/planner.cpp
  src/plan/plan_units.cpp
  src/plan/plan_passes.cpp
  src/plan/plan_targets.cpp
  src/plan/plan_describe.cpp
  src/plan/plan_naive.cpp
  src/plan/plan_traffic.cpp
  src/run/executor_objects.cpp
  src/run/executor_realise.cpp
  src/run/executor_run.cpp
  src/run/target_pool.cpp
  src/run/uniforms.cpp
  src/device/device_checks.cpp
  src/device/null_device.cpp
  ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_includes.cpp
)
set(POSTFX_CORE_PRIVATE_DEPS
  glslang::glslang glslang::SPIRV glslang::HLSL glslang::glslang-default-resource-limits
  SPIRV-Tools-opt SPIRV-Tools-static spirv-cross-core nlohmann_json::nlohmann_json
  PkgConfig::STB)  # PNG strip LUTs (src/effects/lut_strip.cpp)
target_include_directories(postfx_core_base_objects
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/internal)
target_link_libraries(postfx_core_base_objects PRIVATE ${POSTFX_CORE_PRIVATE_DEPS})
# ENABLE_HLSL: Debian's glslang is built with HLSL; the header hides its HLSL options without it.
set_source_files_properties(src/compiler/glslang_compile.cpp PROPERTIES COMPILE_DEFINITIONS ENABLE_HLSL)
postfx_objects(postfx_core_base_objects)

add_library(postfx_core_base STATIC $<TARGET_OBJECTS:postfx_core_base_objects>)
target_include_directories(postfx_core_base PUBLIC ${CMAKE_CURRENT_SOURCE_DIR}/include)
target_link_libraries(postfx_core_base PRIVATE ${POSTFX_CORE_PRIVATE_DEPS})

# The shader headers user HLSL may include as "postfx/...", embedded.
file(GLOB POSTFX_SHADER_HEADERS CONFIGURE_DEPENDS ${PROJECT_SOURCE_DIR}/shaders_src/include/postfx/*.hlsli)
# A list in one command-line argument: ';' would split it, so it travels as '|'.
string(REPLACE ";" "|" shader_header_arg "${POSTFX_SHADER_HEADERS}")
add_custom_command(
  OUTPUT ${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_includes.cpp
  COMMAND ${CMAKE_COMMAND} -DOUTPUT=${CMAKE_CURRENT_BINARY_DIR}/generated/builtin_includes.cpp
          -DFUNCTION=postfx::builtinInclude -DBASE=${PROJECT_SOURCE_DIR}/shaders_src/include
          "-DFILES=${shader_header_arg}" -P ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  DEPENDS ${POSTFX_SHADER_HEADERS} ${PROJECT_SOURCE_DIR}/cmake/EmbedFiles.cmake
  COMMENT "Embedding shader headers"
  VERBATIM)

# The built-in catalogue: the registry of the embedded effects, plus the
# generated sources shaders_src/ adds to this target.
add_library(postfx_core_builtin_objects OBJECT src/builtins/builtin_registry.cpp)
target_include_directories(postfx_core_builtin_objects
  PRIVATE ${CMAKE_CURRENT_SOURCE_DIR}/include ${CMAKE_CURRENT_SOURCE_DIR}/src ${CMAKE_CURRENT_SOURCE_DIR}/internal)
postfx_objects(postfx_core_builtin_objects)

# The library hosts link: the base plus the built-in catalogue. In this build
# (tools, tests) the static archive...
add_library(postfx_core STATIC $<TARGET_OBJECTS:postfx_core_builtin_objects>)
add_library(postfx::core ALIAS postfx_core)
target_link_libraries(postfx_core PUBLIC postfx_core_base)

# ...and, from the same objects, the installed libpostfx_core.so.
if(POSTFX_BUILD_SHARED)
  add_library(postfx_core_shared SHARED
    $<TARGET_OBJECTS:postfx_core_base_objects> $<TARGET_OBJECTS:postfx_core_builtin_objects>)
  target_include_directories(postfx_core_shared
    PUBLIC $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/include> $<INSTALL_INTERFACE:${CMAKE_INSTALL_INCLUDEDIR}>)
  target_link_libraries(postfx_core_shared PRIVATE ${POSTFX_CORE_PRIVATE_DEPS})
  postfx_shared_variant(postfx_core_shared core)
endif()

# The internal headers (see the top of this file), for code inside the
# project only: the shader tool, the tests. Not installed.
add_library(postfx_core_internal INTERFACE)
add_library(postfx::core_internal ALIAS postfx_core_internal)
target_include_directories(postfx_core_internal INTERFACE $<BUILD_INTERFACE:${CMAKE_CURRENT_SOURCE_DIR}/internal>)
