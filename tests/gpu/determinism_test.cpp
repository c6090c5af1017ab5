// Determinism and the threading contract, on every backend (RGBA8 and
// RGBA16F, a multi-pass chain with blur, bloom levels, Sobel and fusion, and
// canny with its change-detected repeat):
// - two runs in one process, a chain built from a fresh registry and one
//   whose shaders come from the disk cache the first wrote: byte-identical;
// - two chains on two devices on two threads at once: the same bytes as one
//   after the other (registry.hpp: one registry per thread; chain.hpp);
// - across processes with LP_NUM_THREADS = 1, 2 and 4 (llvmpipe/lavapipe
//   split the frame into tiles per thread): `Determinism.WriteDigests` writes
//   one digest per output to $POSTFX_DETERMINISM_DIR/digests_<threads>.txt,
//   run three times by ctest (tests/CMakeLists.txt), and
//   `Determinism.SameAcrossThreadCounts` compares the three files.
#include <gtest/gtest.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <sstream>
#include <thread>

#include "postfx/registry.hpp"
#include "postfx/support/test_images.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

namespace fs = std::filesystem;

const std::vector<std::pair<std::string, std::vector<EffectStep>>>& chains() {
  static const std::vector<std::pair<std::string, std::vector<EffectStep>>> c = {
      {"blur_bloom_cartoon_sepia",
       {{"bloom", {}}, {"gaussian_blur", {{"sigma", 3.0}}}, {"cartoon", {}}, {"sepia", {}}, {"monochrome", {}}}},
      {"canny", {{"canny", {}}}},
  };
  return c;
}

uint64_t digest(const Image& img) {
  uint64_t h = 0xcbf29ce484222325ull;
  for (uint8_t b : img.bytes) h = (h ^ b) * 0x100000001b3ull;
  return h;
}

// Every output of every chain, format and backend, by "<backend>/<chain>/<format>".
using Outputs = std::map<std::string, Image>;

Image inputFor(Format f) {
  return encode(support::photoDetailed(97, 61, isFloat(f) ? 4.0 : 1.0, 7), f);
}

Outputs runAll(TestBackend& backend, Registry& registry) {
  Outputs out;
  for (Format f : {Format::RGBA8_UNORM, Format::RGBA16F}) {
    const Image in = inputFor(f);
    for (const auto& [name, steps] : chains())
      out[backend.name() + "/" + name + "/" + std::string(toString(f))] = runChain(backend.device(), registry, in, steps);
  }
  return out;
}

Registry freshRegistry(const fs::path& diskCache) {
  Registry r = Registry::withBuiltins();
  if (!diskCache.empty()) r.setDiskCache(diskCache);
  return r;
}

void expectSame(const Outputs& a, const Outputs& b, const std::string& what) {
  ASSERT_EQ(a.size(), b.size()) << what;
  size_t compared = 0;
  for (const auto& [key, img] : a) {
    auto it = b.find(key);
    ASSERT_NE(it, b.end()) << what << ": " << key;
    ASSERT_FALSE(img.bytes.empty()) << key;
    EXPECT_EQ(img.bytes, it->second.bytes) << what << ": " << key << " differs";
    ++compared;
  }
  std::cout << "  " << what << ": " << compared << " outputs byte-identical\n";
}

fs::path scratch(const std::string& name) {
  const fs::path p = fs::temp_directory_path() / ("postfx_determinism_" + name + "_" + std::to_string(::getpid()));
  fs::remove_all(p);
  return p;
}

class Determinism : public BackendTest {};

TEST_P(Determinism, FreshAndDiskCachedChainsGiveTheSameBytes) {
  const fs::path cache = scratch("cache_" + GetParam());
  Registry first = freshRegistry(cache);
  const Outputs fresh = runAll(*backend_, first);
  Registry second = freshRegistry(cache);
  const Outputs cached = runAll(*backend_, second);
  EXPECT_EQ(second.compileStats().compilations, 0u) << "the second registry compiled from the disk cache";
  EXPECT_GT(second.compileStats().diskHits, 0u);
  expectSame(fresh, cached, GetParam() + " fresh vs disk cache");
  fs::remove_all(cache);
}

INSTANTIATE_TEST_SUITE_P(Backends, Determinism, ::testing::ValuesIn(backendNames()), backendParamName);

// Two backends of each name, each with its own registry: run one after the
// other, then both at once on two threads.
TEST(Threading, TwoChainsOnTwoDevicesOnTwoThreadsMatchOneAfterTheOther) {
  for (const std::string& name : backendNames()) {
    std::string error;
    auto a = createTestBackend(name, error);
    ASSERT_TRUE(a) << error;
    auto b = createTestBackend(name, error);
    ASSERT_TRUE(b) << error;
    Registry ra = freshRegistry({}), rb = freshRegistry({});
    const Outputs alone = runAll(*a, ra);
    Outputs onA, onB;
    // GL: device() makes each context current on the thread that uses it.
    std::thread ta([&] { onA = runAll(*a, ra); });
    std::thread tb([&] { onB = runAll(*b, rb); });
    ta.join();
    tb.join();
    expectSame(alone, onA, name + " thread A vs alone");
    expectSame(alone, onB, name + " thread B vs alone");
    for (auto* backend : {a.get(), b.get()})
      for (const std::string& m : backend->debugMessages()) ADD_FAILURE() << name << ": " << m;
    a->device();  // GL: current here again before destruction (headless.hpp)
    a.reset();
    b->device();
    b.reset();
  }
}

std::string threadsLabel() {
  const char* t = std::getenv("LP_NUM_THREADS");
  return t ? t : "default";
}

fs::path digestDir() {
  const char* d = std::getenv("POSTFX_DETERMINISM_DIR");
  return d ? fs::path(d) : fs::path();
}

// Run by ctest once per LP_NUM_THREADS value (skipped when run by hand
// without POSTFX_DETERMINISM_DIR).
TEST(Determinism, WriteDigests) {
  const fs::path dir = digestDir();
  if (dir.empty()) GTEST_SKIP() << "POSTFX_DETERMINISM_DIR not set (ctest sets it)";
  fs::create_directories(dir);
  std::ofstream out(dir / ("digests_" + threadsLabel() + ".txt"));
  for (const std::string& name : backendNames()) {
    TestBackend& backend = sharedBackend(name);
    DebugMessageGuard guard(backend);
    Registry r = freshRegistry({});
    for (const auto& [key, img] : runAll(backend, r)) {
      ASSERT_FALSE(img.bytes.empty()) << key;
      out << key << " " << std::hex << digest(img) << std::dec << "\n";
    }
  }
  std::cout << "  wrote " << (dir / ("digests_" + threadsLabel() + ".txt")).string() << "\n";
}

TEST(Determinism, SameAcrossThreadCounts) {
  const fs::path dir = digestDir();
  if (dir.empty()) GTEST_SKIP() << "POSTFX_DETERMINISM_DIR not set (ctest sets it)";
  std::map<std::string, std::string> reference;
  for (const char* threads : {"1", "2", "4"}) {
    std::ifstream in(dir / (std::string("digests_") + threads + ".txt"));
    ASSERT_TRUE(in) << "no digests for LP_NUM_THREADS=" << threads << " (the writer tests run first)";
    std::map<std::string, std::string> seen;
    std::string key, value;
    while (in >> key >> value) seen[key] = value;
    ASSERT_FALSE(seen.empty());
    if (reference.empty()) {
      reference = seen;
      continue;
    }
    EXPECT_EQ(seen, reference) << "LP_NUM_THREADS=" << threads << " differs from 1";
  }
  std::cout << "  " << reference.size() << " outputs byte-identical with LP_NUM_THREADS 1, 2 and 4\n";
}

}  // namespace
}  // namespace postfx::testing
