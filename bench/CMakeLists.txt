# postfx_bench: Google Benchmark cases for every backend (docs/benchmarks.md).
# Built with POSTFX_BUILD_BENCHMARKS (tools/build.sh turns it on); the ctest
# entry "bench_smoke" (label bench) runs every case at 128x72 for a moment,
# proving they run; real numbers come from tools/bench_table.py.
add_executable(postfx_bench
  bench_main.cpp
  bench_devices.cpp
  bench_frame.cpp
  bench_scene.cpp
  bench_effects.cpp
  bench_accuracy.cpp
  bench_chain.cpp
  bench_floor.cpp
  bench_fetches.cpp
  bench_startup.cpp
)
target_link_libraries(postfx_bench PRIVATE postfx::core postfx::support postfx::headless postfx::gl postfx::vulkan
                      benchmark::benchmark)
# EGL (libegl-dev): GL on a real GPU without a window system (POSTFX_BENCH_GL=egl,
# tools/bench_gpu.sh); the default is the headless module's OSMesa.
pkg_check_modules(POSTFX_EGL IMPORTED_TARGET egl)
if(POSTFX_EGL_FOUND)
  target_sources(postfx_bench PRIVATE bench_egl.cpp)
  target_link_libraries(postfx_bench PRIVATE PkgConfig::POSTFX_EGL)
  target_compile_definitions(postfx_bench PRIVATE POSTFX_BENCH_HAVE_EGL=1)
endif()
target_compile_definitions(postfx_bench PRIVATE
  POSTFX_BENCH_EFFECTS_DIR="${CMAKE_CURRENT_SOURCE_DIR}/effects"
  POSTFX_BENCH_COPY_EFFECT="${PROJECT_SOURCE_DIR}/tests/effects/copy.pfx"
  POSTFX_BENCH_FLOOR_DIR="${CMAKE_CURRENT_BINARY_DIR}/floors")
postfx_warnings(postfx_bench)

# Smoke mode: tiny frames, the shortest timing Google Benchmark allows; the
# chains' preparation (pipelines, LLVM JIT) dominates. Not a measurement.
# Mesa's shader cache stays on here (unlike the GPU tests, this checks no
# compile messages), in the build tree: the 32 blur variants and the repeated
# effects share shaders, so even a cold run takes 12-16 s here instead of ~80 s
# with the cache disabled (~6 s warm).
add_test(NAME bench_smoke COMMAND postfx_bench --postfx_smoke --benchmark_min_time=0.001)
set_tests_properties(bench_smoke PROPERTIES
  LABELS bench
  TIMEOUT 300
  ENVIRONMENT "MESA_SHADER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")

# The start-up measurement's smoke (bench_startup.cpp): the budget15 chain's
# start-up once per backend at 128x72, through the disk cache in the build
# tree (empty the first time). Proves it runs; its numbers mean nothing.
add_test(NAME bench_startup_smoke
         COMMAND postfx_bench --postfx_startup=warm --postfx_smoke
                 --postfx_cache=${CMAKE_CURRENT_BINARY_DIR}/startup_shader_cache)
set_tests_properties(bench_startup_smoke PROPERTIES
  LABELS bench
  TIMEOUT 120
  ENVIRONMENT "MESA_SHADER_CACHE_DIR=${CMAKE_CURRENT_BINARY_DIR}/mesa_shader_cache")
