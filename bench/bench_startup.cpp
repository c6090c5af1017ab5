// Start-up of the budget15 chain: what a host waits for between deciding to
// run the chain and having its first frame, on a device that already exists.
//
//   postfx_bench --postfx_startup=cold|warm [--postfx_cache=DIR] [--postfx_backend=NAME] [--postfx_size=WxH]
//
// Phases, each timed by a steady clock around it (milliseconds):
//   registry   Registry::withBuiltins() (the built-ins are precompiled SPIR-V
//              in the library; nothing compiles here) + setDiskCache(DIR)
//   insert     a new Chain and its 15 inserts: effect definitions, their
//              resources and device objects; the user effect file's shader
//              compiles here (or comes from the disk cache)
//   plan       Chain::plan: culling, fusion — the fused passes compile here
//              (or come from the disk cache)
//   first      the first apply, sync probe and 4-byte download: realising the
//              plan (targets, pipelines: the driver compiles every pipeline
//              here — Vulkan at vkCreateGraphicsPipelines, GL at first draw)
//              and running the frame
//   steady     the median of the next 3 frames, the same measurement
// "pipelines and driver JIT" is first − steady (the first frame's extra
// work); "to first frame" is registry + insert + plan + first.
// cold: no postfx disk cache (and the caller disables the driver's: Mesa's
// MESA_SHADER_CACHE_DISABLE=true, NVIDIA's __GL_SHADER_DISK_CACHE=0); warm:
// DIR filled by an earlier process (tools/bench_table.py primes it), the
// driver's cache on. The input upload, the device and the probe are the
// host's and the bench's and made before the clock starts.
// One line per backend: "postfx_startup {json}".
#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <memory>

#include "bench_cases.hpp"
#include "bench_devices.hpp"
#include "postfx/image.hpp"
#include "postfx/support/test_images.hpp"

namespace postfx::bench {
namespace {

using Clock = std::chrono::steady_clock;
double msSince(Clock::time_point t0) { return std::chrono::duration<double, std::milli>(Clock::now() - t0).count(); }

struct Phases {
  double registry = 0, insert = 0, plan = 0, first = 0, steady = 0;
  uint64_t compilations = 0, diskHits = 0, memoryHits = 0;
  size_t passes = 0;
};

Result<Phases> measure(Device& device, const std::string& cacheDir, Size size) {
  Phases ph;
  const Image image = encode(support::photoLike(size.width, size.height, 16.0), Format::RGBA16F);
  auto input = device.createTexture({image.width, image.height, image.format});
  if (!input) return input.error();
  struct Release {
    Device& d;
    TextureHandle t;
    ~Release() { d.destroyTexture(t); }
  } release{device, *input};
  if (Status s = device.upload(*input, image.bytes); !s) return s.error();
  // The probe (the bench's, not the chain's start-up): its own registry, warmed on the input.
  Registry probeRegistry = Registry::withBuiltins();
  ChainOptions probeOptions;
  probeOptions.outputFormat = Format::RGBA8_UNORM;
  Chain probe(device, probeRegistry, probeOptions);
  if (auto h = probe.insert(POSTFX_BENCH_EFFECTS_DIR "/sync_probe.pfx"); !h) return h.error();
  std::array<uint8_t, 4> texel{};
  auto wait = [&](TextureHandle t) -> Status {
    auto p = probe.apply({t, 0.0, 1.0 / 30.0});
    if (!p) return p.error();
    return device.download(*p, texel);
  };
  POSTFX_TRY(wait(*input));

  auto t0 = Clock::now();
  auto registry = std::make_unique<Registry>(Registry::withBuiltins());
  if (!cacheDir.empty()) registry->setDiskCache(cacheDir);
  ph.registry = msSince(t0);

  t0 = Clock::now();
  ChainOptions options;
  options.outputFormat = Format::RGBA8_SRGB;
  auto chain = std::make_unique<Chain>(device, *registry, options);
  for (const Step& step : budget15())
    if (auto h = chain->insert(step.effect, step.params); !h) return h.error();
  ph.insert = msSince(t0);

  t0 = Clock::now();
  auto plan = chain->plan({image.width, image.height, image.format});
  if (!plan) return plan.error();
  ph.plan = msSince(t0);
  ph.passes = plan->passes.size();

  double time = 0.0;
  auto frame = [&]() -> Status {
    auto out = chain->apply({*input, time, 1.0 / 30.0});
    time += 1.0 / 30.0;
    if (!out) return out.error();
    return wait(*out);
  };
  t0 = Clock::now();
  POSTFX_TRY(frame());
  ph.first = msSince(t0);
  std::array<double, 3> steady{};
  for (double& s : steady) {
    t0 = Clock::now();
    POSTFX_TRY(frame());
    s = msSince(t0);
  }
  std::sort(steady.begin(), steady.end());
  ph.steady = steady[1];
  const auto& stats = registry->compileStats();
  ph.compilations = stats.compilations;
  ph.diskHits = stats.diskHits;
  ph.memoryHits = stats.memoryHits;
  chain.reset();  // before its registry
  return ph;
}

}  // namespace

int runStartup(const std::string& mode, const std::string& cacheDir, Size size, const std::string& onlyBackend) {
  if (mode != "cold" && mode != "warm") {
    std::fprintf(stderr, "postfx_bench: --postfx_startup=%s: expected cold or warm\n", mode.c_str());
    return 2;
  }
  if (mode == "warm" && cacheDir.empty()) {
    std::fprintf(stderr, "postfx_bench: --postfx_startup=warm needs --postfx_cache=DIR (filled by an earlier run)\n");
    return 2;
  }
  int failed = 0;
  for (const std::string& name : backendNames()) {
    if (!onlyBackend.empty() && name != onlyBackend) continue;
    auto b = backend(name);
    if (!b) {
      std::fprintf(stderr, "postfx_bench: backend %s: %s\n", name.c_str(), b.error().describe().c_str());
      ++failed;
      continue;
    }
    Device& device = (*b)->device();
    auto ph = measure(device, mode == "warm" ? cacheDir : "", size);
    if (!ph) {
      std::fprintf(stderr, "postfx_bench: start-up on %s: %s\n", name.c_str(), ph.error().describe().c_str());
      ++failed;
      continue;
    }
    const double toFirst = ph->registry + ph->insert + ph->plan + ph->first;
    std::printf(
        "postfx_startup {\"backend\": \"%s\", \"device\": \"%s\", \"mode\": \"%s\", \"size\": \"%ux%u\", "
        "\"registry_ms\": %.3f, \"insert_ms\": %.3f, \"plan_ms\": %.3f, \"first_frame_ms\": %.3f, "
        "\"steady_frame_ms\": %.3f, \"pipelines_jit_ms\": %.3f, \"to_first_frame_ms\": %.3f, "
        "\"compilations\": %llu, \"disk_hits\": %llu, \"memory_hits\": %llu, \"passes\": %zu}\n",
        name.c_str(), device.info().deviceName.c_str(), mode.c_str(), size.width, size.height, ph->registry, ph->insert,
        ph->plan, ph->first, ph->steady, std::max(0.0, ph->first - ph->steady), toFirst,
        (unsigned long long)ph->compilations, (unsigned long long)ph->diskHits, (unsigned long long)ph->memoryHits,
        ph->passes);
    std::fflush(stdout);
  }
  releaseBackends();
  return failed > 0 ? 1 : 0;
}

}  // namespace postfx::bench
