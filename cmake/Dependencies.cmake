# Every external dependency of postfx, found in one place. All come from Debian
# packages (tools/debian-packages.txt lists them; tools/setup.sh installs them).
# Nothing is vendored or downloaded.
find_package(Threads REQUIRED)
find_package(glslang CONFIG REQUIRED)          # glslang-dev: glslang::glslang, ::SPIRV, ::HLSL
find_package(SPIRV-Tools CONFIG REQUIRED)      # spirv-tools: SPIRV-Tools-static
find_package(SPIRV-Tools-opt CONFIG REQUIRED)  # spirv-tools: SPIRV-Tools-opt
find_package(spirv_cross_core CONFIG REQUIRED) # spirv-cross: spirv-cross-core
find_package(spirv_cross_glsl CONFIG REQUIRED) # spirv-cross: spirv-cross-glsl
find_package(nlohmann_json 3 CONFIG REQUIRED)  # nlohmann-json3-dev
find_package(glm CONFIG REQUIRED)              # libglm-dev
find_package(PkgConfig REQUIRED)
pkg_check_modules(STB REQUIRED IMPORTED_TARGET stb)  # libstb-dev

if(POSTFX_BUILD_VULKAN)
  find_package(Vulkan REQUIRED)                # libvulkan-dev
endif()
if(POSTFX_BUILD_GL)
  pkg_check_modules(OSMESA REQUIRED IMPORTED_TARGET osmesa)  # libosmesa6-dev
  find_path(POSTFX_GLCOREARB_DIR GL/glcorearb.h REQUIRED)   # libgl-dev
endif()
if(POSTFX_BUILD_TOOLS)
  find_package(TinyGLTF CONFIG REQUIRED)       # libtinygltf-dev: TinyGLTF::TinyGLTF (the demo's glTF loader)
  find_package(glfw3 3.3 CONFIG REQUIRED)      # libglfw3-dev: glfw (the demo's windowed mode)
endif()
if(POSTFX_BUILD_TESTS)
  find_package(GTest CONFIG REQUIRED)          # libgtest-dev
endif()
if(POSTFX_BUILD_BENCHMARKS)
  find_package(benchmark CONFIG REQUIRED)      # libbenchmark-dev
endif()
