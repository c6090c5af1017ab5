// postfx_bench: every case of bench_effects/accuracy/chain.cpp on every
// backend, as Google Benchmark benchmarks named "<backend>/<case>".
//
//   postfx_bench [--postfx_size=WxH | --postfx_smoke] [Google Benchmark flags]
//   postfx_bench --postfx_startup=cold|warm [--postfx_cache=DIR] [--postfx_backend=NAME] [--postfx_size=WxH]
//
// The second form measures the budget15 chain's start-up instead
// (bench_startup.cpp) and prints one "postfx_startup {json}" line per backend.
// Size: --postfx_size, else $POSTFX_BENCH_SIZE, else 1920x1080;
// --postfx_smoke is 128x72 (CI: proves every case runs, measures nothing).
// Times mean something only as ratios to the copy pass of the same run
// (counter x_copy; tools/bench_table.py writes the table): here the
// rasteriser is a CPU (docs/benchmarks.md).
#include <benchmark/benchmark.h>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <optional>
#include <string>
#include <vector>

#include "bench_cases.hpp"
#include "bench_devices.hpp"
#include "bench_floor.hpp"

namespace {

std::optional<postfx::bench::Size> parseSize(const char* text) {
  unsigned w = 0, h = 0;
  char tail = 0;
  if (std::sscanf(text, "%ux%u%c", &w, &h, &tail) != 2 || w == 0 || h == 0 || w > 16384 || h > 16384)
    return std::nullopt;
  return postfx::bench::Size{w, h};
}

}  // namespace

int main(int argc, char** argv) {
  using namespace postfx::bench;
  Size size;
  const char* sizeText = std::getenv("POSTFX_BENCH_SIZE");
  std::string startup, cacheDir, onlyBackend;
  // Take our flags out before Google Benchmark sees the rest.
  int kept = 1;
  for (int i = 1; i < argc; ++i) {
    if (std::strncmp(argv[i], "--postfx_startup=", 17) == 0) {
      startup = argv[i] + 17;
    } else if (std::strncmp(argv[i], "--postfx_cache=", 15) == 0) {
      cacheDir = argv[i] + 15;
    } else if (std::strncmp(argv[i], "--postfx_backend=", 17) == 0) {
      onlyBackend = argv[i] + 17;
    } else if (std::strncmp(argv[i], "--postfx_size=", 14) == 0) {
      sizeText = argv[i] + 14;
    } else if (std::strcmp(argv[i], "--postfx_smoke") == 0) {
      sizeText = "128x72";
      minFrames() = 1;
    } else if (std::strncmp(argv[i], "--postfx_min_frames=", 20) == 0) {
      minFrames() = size_t(std::max(1, std::atoi(argv[i] + 20)));
    } else {
      argv[kept++] = argv[i];
    }
  }
  argc = kept;
  if (sizeText != nullptr) {
    auto parsed = parseSize(sizeText);
    if (!parsed) {
      std::fprintf(stderr, "postfx_bench: size '%s' is not WxH (1..16384 each)\n", sizeText);
      return 2;
    }
    size = *parsed;
  }
  if (!startup.empty()) return runStartup(startup, cacheDir, size, onlyBackend);  // bench_startup.cpp

  benchmark::Initialize(&argc, argv);
  if (benchmark::ReportUnrecognizedArguments(argc, argv)) return 2;
  benchmark::AddCustomContext("postfx_size", std::to_string(size.width) + "x" + std::to_string(size.height));
  benchmark::AddCustomContext("postfx_wait", "apply + 1x1 sync probe + 4-byte download per iteration");

  // Each single-effect case is followed by its fetch floor (bench_floor.hpp),
  // measured right after it on the same backend.
  std::vector<Case> cases;
  for (auto* group : {&effectCases, &accuracyCases}) {
    for (Case& c : group()) {
      const bool floored = !c.unit && c.steps.size() == 1 && c.name.rfind("unit/", 0) != 0;
      cases.push_back(c);
      if (floored) cases.push_back(floorCase(c));
    }
  }
  for (Case& c : chainCases()) cases.push_back(std::move(c));
  // The unit once more at the end of each backend's cases: its time against
  // the first shows how far the machine's speed drifted during the run.
  for (const Case& c : effectCases())
    if (c.unit) {
      Case again = c;
      again.name = "unit/copy-end";
      again.unit = false;
      cases.push_back(std::move(again));
    }
  for (const std::string& backend : backendNames())
    for (const Case& c : cases) {
      benchmark::RegisterBenchmark((backend + "/" + c.name).c_str(),
                                   [backend, c, size](benchmark::State& state) { runCase(state, backend, c, size); })
          ->UseRealTime()
          ->Unit(benchmark::kMillisecond);
    }

  benchmark::RunSpecifiedBenchmarks();
  releasePrepared();
  releaseBackends();
  benchmark::Shutdown();
  if (failedCases() > 0) {
    std::fprintf(stderr, "postfx_bench: %d benchmark(s) failed (see error_message above)\n", failedCases());
    return 1;
  }
  return 0;
}
