cmake_minimum_required(VERSION 3.25)
project(postfx VERSION 0.1.0 LANGUAGES CXX)

set(CMAKE_CXX_STANDARD 20)
set(CMAKE_CXX_STANDARD_REQUIRED ON)
set(CMAKE_CXX_EXTENSIONS OFF)
set(CMAKE_POSITION_INDEPENDENT_CODE ON)
if(NOT CMAKE_BUILD_TYPE AND NOT CMAKE_CONFIGURATION_TYPES)
  set(CMAKE_BUILD_TYPE RelWithDebInfo CACHE STRING "" FORCE)
endif()

set(POSTFX_TOP_LEVEL ${PROJECT_IS_TOP_LEVEL})
option(POSTFX_BUILD_GL "Build the OpenGL backend" ON)
option(POSTFX_BUILD_VULKAN "Build the Vulkan backend" ON)
option(POSTFX_BUILD_TESTS "Build the tests" ${POSTFX_TOP_LEVEL})
option(POSTFX_BUILD_TOOLS "Build the postfx command-line tool and demo" ${POSTFX_TOP_LEVEL})
option(POSTFX_BUILD_BENCHMARKS "Build the benchmarks" OFF)
# libFuzzer targets under fuzz/ (clang only; tools/fuzz.sh configures a build
# folder of its own with them). Adds the fuzzing sanitizers to every target of
# that build; a normal build is unchanged.
option(POSTFX_BUILD_FUZZERS "Build the libFuzzer targets (clang)" OFF)
if(POSTFX_BUILD_FUZZERS)
  add_compile_options(-fsanitize=fuzzer-no-link,address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# AddressSanitizer + UndefinedBehaviorSanitizer build (tools/sanitize.sh runs
# the unit, CLI and Vulkan tests in one). vptr is off: Debian's glslang is
# built without RTTI, so UBSan's dynamic-type check cannot read its classes.
option(POSTFX_SANITIZE "Build everything with -fsanitize=address,undefined" OFF)
if(POSTFX_SANITIZE)
  add_compile_options(-fsanitize=address,undefined -fno-sanitize=vptr -fno-sanitize-recover=undefined
                      -fno-omit-frame-pointer)
  add_link_options(-fsanitize=address,undefined)
endif()

# The installable shared libraries, their install rules (cmake --install,
# docs/install.md) and the tests that consume them from a prefix. Off in
# sanitizer/fuzzer builds, whose runtimes are linked into executables only,
# and when postfx is a subproject (add_subdirectory: the parent links the
# static targets and installs what it chooses).
if(POSTFX_BUILD_FUZZERS OR POSTFX_SANITIZE OR NOT POSTFX_TOP_LEVEL)
  set(postfx_shared_default OFF)
else()
  set(postfx_shared_default ON)
endif()
option(POSTFX_BUILD_SHARED "Build and install the shared libraries" ${postfx_shared_default})

include(GNUInstallDirs)
include(cmake/Dependencies.cmake)
include(cmake/Warnings.cmake)
include(cmake/LibraryVariants.cmake)

add_subdirectory(core)
add_subdirectory(shaders_src)
if(POSTFX_BUILD_GL)
  add_subdirectory(backends/gl)
endif()
if(POSTFX_BUILD_VULKAN)
  add_subdirectory(backends/vulkan)
endif()
add_subdirectory(support)
if(POSTFX_BUILD_SHARED)
  include(cmake/Install.cmake)
endif()
if(POSTFX_BUILD_TOOLS)
  add_subdirectory(cli)
  add_subdirectory(demo)
endif()
if(POSTFX_BUILD_TESTS)
  enable_testing()
  add_subdirectory(tests)
endif()
if(POSTFX_BUILD_FUZZERS)
  add_subdirectory(fuzz)
endif()
if(POSTFX_BUILD_BENCHMARKS)
  enable_testing()  # bench/ adds a smoke-mode ctest entry (label "bench")
  add_subdirectory(bench)
endif()
