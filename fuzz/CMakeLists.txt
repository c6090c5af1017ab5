# libFuzzer targets (POSTFX_BUILD_FUZZERS, clang only): image decoding, the
# CLI's argument parser, the demo's glTF loader, the effect-file parser and
# linker, LUT files (.cube and PNG strips). Built in their own build
# folder by tools/fuzz.sh with -fsanitize=fuzzer,address,undefined; the
# top-level CMakeLists adds the sanitizer flags to everything in that build.
if(NOT CMAKE_CXX_COMPILER_ID STREQUAL "Clang")
  message(FATAL_ERROR "POSTFX_BUILD_FUZZERS needs clang (libFuzzer): -DCMAKE_CXX_COMPILER=clang++-14")
endif()
find_package(TinyGLTF CONFIG REQUIRED)

# The image, CLI and glTF targets need only the core's basics (errors,
# formats, images, colour): a slice of it, so those build fast. The effect
# and LUT targets link the whole core without its built-ins.
add_library(postfx_fuzz_core_slice STATIC
  ${PROJECT_SOURCE_DIR}/core/src/error.cpp
  ${PROJECT_SOURCE_DIR}/core/src/format.cpp
  ${PROJECT_SOURCE_DIR}/core/src/color.cpp
  ${PROJECT_SOURCE_DIR}/core/src/image.cpp)
target_include_directories(postfx_fuzz_core_slice PUBLIC ${PROJECT_SOURCE_DIR}/core/include)

# The support library's image files and effect-spec parsing, the CLI's parser.
add_library(postfx_fuzz_support STATIC
  ${PROJECT_SOURCE_DIR}/support/src/image_io.cpp
  ${PROJECT_SOURCE_DIR}/support/src/radiance_hdr.cpp
  ${PROJECT_SOURCE_DIR}/support/src/png16_writer.cpp
  ${PROJECT_SOURCE_DIR}/support/src/atomic_file.cpp
  ${PROJECT_SOURCE_DIR}/support/src/effect_spec.cpp
  ${PROJECT_SOURCE_DIR}/cli/cli_args.cpp
  ${PROJECT_SOURCE_DIR}/support/src/test_images.cpp
  entry_image.cpp
  entry_cli_args.cpp)
target_include_directories(postfx_fuzz_support PUBLIC ${PROJECT_SOURCE_DIR}/support/include ${PROJECT_SOURCE_DIR}/cli
                           ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(postfx_fuzz_support PUBLIC postfx_fuzz_core_slice PRIVATE PkgConfig::STB)

# The demo's glTF loading and validation, nothing of its renderer.
add_library(postfx_fuzz_gltf STATIC
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_loader.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_accessors.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_validate.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_validate_graph.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_mesh.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_convert.cpp
  ${PROJECT_SOURCE_DIR}/demo/scene/gltf_animations.cpp
  entry_gltf.cpp)
target_include_directories(postfx_fuzz_gltf PUBLIC ${PROJECT_SOURCE_DIR}/demo ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(postfx_fuzz_gltf PUBLIC postfx_fuzz_core_slice glm::glm TinyGLTF::TinyGLTF)

# Effect files and LUT files: the core's parsers, linker and shader compiler.
add_library(postfx_fuzz_core_entries STATIC entry_effect.cpp entry_cube.cpp)
target_include_directories(postfx_fuzz_core_entries PUBLIC ${CMAKE_CURRENT_SOURCE_DIR})
target_link_libraries(postfx_fuzz_core_entries PUBLIC postfx_core_base postfx::core_internal)

foreach(target IN ITEMS image cli_args gltf effect cube)
  add_executable(fuzz_${target} fuzz_${target}.cpp)
  target_link_options(fuzz_${target} PRIVATE -fsanitize=fuzzer)
endforeach()
target_link_libraries(fuzz_image PRIVATE postfx_fuzz_support)
target_link_libraries(fuzz_cli_args PRIVATE postfx_fuzz_support)
target_link_libraries(fuzz_gltf PRIVATE postfx_fuzz_gltf)
target_link_libraries(fuzz_effect PRIVATE postfx_fuzz_core_entries)
target_link_libraries(fuzz_cube PRIVATE postfx_fuzz_core_entries)

# Small seed images, generated (tools/fuzz.sh runs it into the corpus folder).
add_executable(fuzz_make_seeds make_seeds.cpp)
target_link_libraries(fuzz_make_seeds PRIVATE postfx_fuzz_support)

# The demo's bundled scene generator: its .gltf (+ .bin) and .glb are the glTF seeds.
add_executable(fuzz_scene_gen ${PROJECT_SOURCE_DIR}/demo/scene_gen/main.cpp ${PROJECT_SOURCE_DIR}/demo/scene_gen/gltf_writer.cpp
               ${PROJECT_SOURCE_DIR}/demo/scene_gen/meshes.cpp ${PROJECT_SOURCE_DIR}/demo/scene_gen/textures.cpp
               ${PROJECT_SOURCE_DIR}/demo/scene_gen/bundled_scene.cpp)
target_include_directories(fuzz_scene_gen PRIVATE ${PROJECT_SOURCE_DIR}/demo)
target_link_libraries(fuzz_scene_gen PRIVATE glm::glm nlohmann_json::nlohmann_json PkgConfig::STB)
