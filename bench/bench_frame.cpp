#include "bench_frame.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdio>
#include <map>
#include <memory>
#include <string_view>
#include <tuple>
#include <type_traits>
#include <vector>

#include "bench_devices.hpp"
#include "bench_floor.hpp"
#include "bench_scene.hpp"
#include "postfx/support/test_images.hpp"

namespace postfx::bench {
namespace {

constexpr int kWarmupFrames = 2;  // pipelines, JIT, plan, uniform ring: in place after the first
constexpr double kFrameDt = 1.0 / 30.0;

Registry& registry() {
  static Registry r = Registry::withBuiltins();
  return r;
}

std::string format(const ParamValue& v) {
  return std::visit(
      [](const auto& x) -> std::string {
        using T = std::decay_t<decltype(x)>;
        char buf[32];
        if constexpr (std::is_same_v<T, bool>) {
          return x ? "true" : "false";
        } else if constexpr (std::is_same_v<T, int64_t>) {
          return std::to_string(x);
        } else if constexpr (std::is_same_v<T, double>) {
          std::snprintf(buf, sizeof buf, "%g", x);
          return buf;
        } else if constexpr (std::is_same_v<T, std::string>) {
          return x;
        } else {
          std::string s;
          for (double c : x) {
            std::snprintf(buf, sizeof buf, "%g", c);
            s += (s.empty() ? "" : ";") + std::string(buf);
          }
          return s;
        }
      },
      v);
}

const Image& inputImage(Input kind, Size size) {
  static std::map<std::tuple<int, uint32_t, uint32_t>, Image> cache;
  auto& slot = cache[{int(kind), size.width, size.height}];
  if (slot.bytes.empty()) {
    slot = kind == Input::Ldr ? encode(support::photoLike(size.width, size.height), Format::RGBA8_SRGB)
                              : encode(support::photoLike(size.width, size.height, 16.0), Format::RGBA16F);
  }
  return slot;
}

Error context(const std::string& what, const Error& e) {
  Error out = e;
  out.message = what + ": " + e.message;
  return out;
}

// One chain on its uploaded input, followed by the sync probe.
class Measured {
 public:
  static Result<std::unique_ptr<Measured>> create(Device& device, const std::vector<Step>& steps, Input input,
                                                  const ChainOptions& options, Size size) {
    std::unique_ptr<Measured> m(new Measured(device));
    const Image& image = inputImage(input, size);
    auto tex = device.createTexture({image.width, image.height, image.format});
    if (!tex) return context("input texture", tex.error());
    m->input_ = *tex;
    if (Status s = device.upload(m->input_, image.bytes); !s) return context("input upload", s.error());

    m->chain_ = std::make_unique<Chain>(device, registry(), options);
    for (const Step& step : steps)
      if (auto h = m->chain_->insert(step.effect, step.params); !h) return context("insert " + step.effect, h.error());
    ChainOptions probeOptions;
    probeOptions.outputFormat = Format::RGBA8_UNORM;  // 4 bytes to read back, whatever the chain's output
    m->probe_ = std::make_unique<Chain>(device, registry(), probeOptions);
    if (auto h = m->probe_->insert(POSTFX_BENCH_EFFECTS_DIR "/sync_probe.pfx"); !h)
      return context("insert sync_probe", h.error());

    auto plan = m->chain_->plan({image.width, image.height, image.format});
    if (!plan) return context("plan", plan.error());
    m->passes_ = plan->passes.size();
    m->plan_ = *plan;
    // Scene buffers, only for chains whose plan reads them.
    const SceneImages* scene = nullptr;
    for (auto [needed, slot, name] : {std::tuple{plan->inputs.depth, &m->depth_, "depth"},
                                      std::tuple{plan->inputs.normals, &m->normals_, "normals"},
                                      std::tuple{plan->inputs.velocity, &m->velocity_, "velocity"},
                                      std::tuple{plan->inputs.masks, &m->masks_, "masks"}}) {
      if (!needed) continue;
      if (scene == nullptr) scene = &sceneImages(size);
      const Image& buffer = name == std::string_view("depth")     ? scene->depth
                            : name == std::string_view("normals") ? scene->normals
                            : name == std::string_view("masks")   ? scene->masks
                                                                  : scene->velocity;
      auto t = device.createTexture({buffer.width, buffer.height, buffer.format});
      if (!t) return context(std::string("scene ") + name, t.error());
      *slot = *t;
      if (Status st = device.upload(*t, buffer.bytes); !st) return context(std::string("scene ") + name, st.error());
    }
    for (int i = 0; i < kWarmupFrames; ++i)
      if (Status s = m->frame(); !s) return context("warm-up frame", s.error());
    return m;
  }

  // The caller makes the device's context current (GL) before destroying.
  ~Measured() {
    probe_.reset();
    chain_.reset();
    for (TextureHandle t : {input_, depth_, normals_, velocity_, masks_})
      if (t) device_.destroyTexture(t);
  }

  // One frame: apply (records and submits), probe, 1×1 download (waits).
  Status frame() {
    const double time = double(frames_++) * kFrameDt;
    auto out = chain_->apply({input_, time, kFrameDt, depth_, normals_, velocity_, masks_});
    if (!out) return context("apply", out.error());
    auto probe = probe_->apply({*out, time, kFrameDt});
    if (!probe) return context("sync probe apply", probe.error());
    return device_.download(*probe, texel_);
  }

  const Chain& chain() const { return *chain_; }
  size_t passes() const { return passes_; }
  const Plan& plan() const { return plan_; }

 private:
  explicit Measured(Device& device) : device_(device) {}

  Device& device_;
  TextureHandle input_, depth_, normals_, velocity_, masks_;
  std::unique_ptr<Chain> chain_;
  std::unique_ptr<Chain> probe_;
  std::array<uint8_t, 4> texel_{};
  uint64_t frames_ = 0;
  size_t passes_ = 0;
  Plan plan_;
};

// The unit (the copy pass on the LDR input) of each backend and size, made
// once and shared by every case on that backend: its chain is the same for
// all, and making it per case doubled the preparation time (the smoke's).
struct UnitSlot {
  std::string key;
  Backend* backend = nullptr;
  std::unique_ptr<Measured> unit;
};
std::vector<UnitSlot>& units() {
  static std::vector<UnitSlot> all;
  return all;
}
Result<Measured*> unitFor(Backend& backend, const std::string& backendName, Size size) {
  const std::string key = backendName + "/" + std::to_string(size.width) + "x" + std::to_string(size.height);
  for (UnitSlot& u : units())
    if (u.key == key) return u.unit.get();
  auto unit = Measured::create(backend.device(), {{copyEffect(), {}}}, Input::Ldr, {}, size);
  if (!unit) return context("unit (copy)", unit.error());
  units().push_back({key, &backend, std::move(*unit)});
  return units().back().unit.get();
}

// A case ready to run: the measured chain, and the unit whose frames are
// interleaved with it.
struct Prepared {
  Backend* backend = nullptr;
  std::unique_ptr<Measured> measured;
  Measured* unit = nullptr;
  std::vector<double> caseFrames, unitFrames;  // seconds per frame in the current run

  static Result<std::unique_ptr<Prepared>> create(Backend& backend, const std::string& backendName, const Case& c,
                                                  Size size) {
    auto p = std::make_unique<Prepared>();
    p->backend = &backend;
    Device& device = backend.device();
    auto measured = Measured::create(device, c.steps, c.input, c.options, size);
    if (!measured) return measured.error();
    p->measured = std::move(*measured);
    auto unit = unitFor(backend, backendName, size);
    if (!unit) return unit.error();
    p->unit = *unit;
    p->caseFrames.reserve(1 << 16);
    p->unitFrames.reserve(1 << 16);
    return p;
  }
  ~Prepared() {
    if (backend != nullptr) backend->device();  // GL: its context must be current while the chains release
    measured.reset();
  }
};

struct PreparedSlot {
  std::string key;
  std::string floorSummary;  // a floor case's fetches per pass ("11+11+8+3+9x16+1")
  std::unique_ptr<Prepared> prepared;
};
PreparedSlot& slot() {
  static PreparedSlot s;
  return s;
}

std::map<std::string, uint32_t>& runsByCase() {
  static std::map<std::string, uint32_t> runs;
  return runs;
}

int& failures() {
  static int n = 0;
  return n;
}

void fail(benchmark::State& state, const std::string& message) {
  ++failures();
  state.SkipWithError(message.c_str());
}

}  // namespace

std::string caseName(const std::string& group, const Step& step, Input input) {
  std::string name = group + "/" + step.effect;
  for (size_t i = 0; i < step.params.size(); ++i)
    name += (i == 0 ? ":" : ",") + step.params[i].first + "=" + format(step.params[i].second);
  if (input == Input::Hdr) name += "@rgba16f";
  return name;
}

const std::string& copyEffect() {
  static const std::string path = POSTFX_BENCH_COPY_EFFECT;
  return path;
}

void runCase(benchmark::State& state, const std::string& backendName, const Case& c, Size size) {
  auto found = backend(backendName);
  if (!found) {
    fail(state, "backend " + backendName + ": " + found.error().describe());
    return;
  }
  PreparedSlot& s = slot();
  const std::string key = backendName + "/" + c.name + "/" + std::to_string(size.width) + "x" + std::to_string(size.height);
  if (s.key != key) {
    s.prepared.reset();  // one prepared case at a time: 1080p targets add up
    s.key.clear();
    Case prepared = c;
    if (c.floorOf) {  // the floor's effect file, written now (it follows the effect case's runs)
      std::string summary;
      auto path = writeFloorEffect(*c.floorOf, size, recordedRuns(backendName, c.floorOf->name), summary);
      if (!path) {
        fail(state, c.name + ": " + path.error().describe());
        return;
      }
      prepared.steps = {{*path, {}}};
      s.floorSummary = summary;
    } else {
      s.floorSummary.clear();
    }
    auto p = Prepared::create(**found, backendName, prepared, size);
    if (!p) {
      fail(state, c.name + " on " + backendName + ": " + p.error().describe());
      return;
    }
    s.prepared = std::move(*p);
    s.key = key;
  }
  Prepared& p = *s.prepared;
  const Device& device = p.backend->device();
  // The label: the device, and for a floor its fetches per pass (tools/bench_table.py splits at " | ").
  state.SetLabel(s.floorSummary.empty() ? device.info().deviceName
                                        : device.info().deviceName + " | fetches " + s.floorSummary);

  // The timed loop: one case frame per iteration. Between iterations, with
  // the timer paused, copy frames (the unit) until their time reaches
  // kUnitShare of the case's time so far, at least one per iteration: both
  // are sampled over the same seconds, so a machine whose speed drifts (2
  // shared cores) moves both alike. x_copy compares medians (a burst of load
  // during a few frames moves neither); a case slower than min_time is timed
  // over one frame, its median.
  constexpr double kUnitShare = 0.25;
  using Clock = std::chrono::steady_clock;
  double caseSeconds = 0, unitSeconds = 0;
  std::vector<double>& caseFrames = p.caseFrames;
  std::vector<double>& unitFrames = p.unitFrames;
  caseFrames.clear();
  unitFrames.clear();
  auto record = [](std::vector<double>& v, double t) {
    if (v.size() < v.capacity()) v.push_back(t);  // reserved at preparation: no allocation here
  };
  // One case frame, timed.
  auto caseFrame = [&]() -> Status {
    const auto t0 = Clock::now();
    Status st = p.measured->frame();
    const double t = std::chrono::duration<double>(Clock::now() - t0).count();
    caseSeconds += t;
    record(caseFrames, t);
    return st;
  };
  // Unit frames until they add up to kUnitShare of the case's time (at least one).
  auto unitFramesAfter = [&](Status st) -> Status {
    do {
      const auto u0 = Clock::now();
      if (st) st = p.unit->frame();
      const double u = std::chrono::duration<double>(Clock::now() - u0).count();
      unitSeconds += u;
      record(unitFrames, u);
    } while (st && unitSeconds < kUnitShare * caseSeconds);
    return st;
  };
  auto sample = [&]() -> Status { return unitFramesAfter(caseFrame()); };
  for (auto _ : state) {
    Status st = caseFrame();
    state.PauseTiming();
    st = unitFramesAfter(st);
    state.ResumeTiming();
    if (!st) {
      fail(state, c.name + " on " + backendName + ": " + st.error().describe());
      break;
    }
  }
  // A case slower than the min time got one or two frames from Google
  // Benchmark: more, outside its timing, until the medians have minFrames()
  // (chains: at least 5), so one burst of load does not make the number.
  const size_t wanted = minFrames() <= 1 ? 0 : std::max<size_t>(minFrames(), c.fps ? 5 : 0);
  while (!state.error_occurred() && !caseFrames.empty() && caseFrames.size() < wanted) {
    if (Status st = sample(); !st) {
      fail(state, c.name + " on " + backendName + ": " + st.error().describe());
      break;
    }
  }
  if (state.error_occurred() || caseFrames.empty() || unitFrames.empty()) return;

  auto median = [](std::vector<double>& v) {
    std::nth_element(v.begin(), v.begin() + ptrdiff_t(v.size() / 2), v.end());
    return v[v.size() / 2];
  };
  const double perFrame = median(caseFrames);
  const double unitFrame = median(unitFrames);
  state.counters["x_copy"] = perFrame / unitFrame;
  state.counters["copy_ms"] = unitFrame * 1e3;
  state.counters["frames"] = double(caseFrames.size());
  state.counters["passes"] = double(p.measured->passes());
  // Where a plan's saving comes from (planned vs naive): traffic and memory.
  const Plan& plan = p.measured->plan();
  state.counters["written_mb"] = double(plan.bytesWritten) / 1e6;
  state.counters["read_mb"] = double(plan.bytesRead) / 1e6;
  state.counters["targets_mb"] = double(plan.targetBytes) / 1e6;
  state.counters["fused"] = double(plan.fusedPasses);
  if (c.fps) state.counters["fps"] = 1.0 / perFrame;
  for (const IterationReport& r : p.measured->chain().lastIterations()) {
    runsByCase()[backendName + "/" + c.name] = r.iterations;
    state.counters["runs"] = double(r.iterations);
    state.counters["bound"] = double(r.bound);
    state.counters["converged"] = r.converged ? 1.0 : 0.0;
  }
}

int failedCases() { return failures(); }

size_t& minFrames() {
  static size_t n = 3;
  return n;
}

uint32_t recordedRuns(const std::string& backend, const std::string& caseName) {
  auto it = runsByCase().find(backend + "/" + caseName);
  return it == runsByCase().end() ? 0 : it->second;
}

void releasePrepared() {
  slot().prepared.reset();
  slot().key.clear();
  for (UnitSlot& u : units()) {
    u.backend->device();  // GL: current while the chain releases
    u.unit.reset();
  }
  units().clear();
}

}  // namespace postfx::bench
