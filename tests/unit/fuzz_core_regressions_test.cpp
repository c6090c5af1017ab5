// The core's fuzz targets (effect files, LUT files): their committed
// regression inputs replayed through the fuzzers' entry points, and a few
// inputs of the kinds the fuzzers start from, so the entries themselves are
// known to run (an entry that aborted on a good input would hide findings).
#include "../fuzz/fuzz_entries.hpp"
#include "unit/effect_file_text.hpp"
#include "unit/fuzz_replay.hpp"

namespace postfx::testing {
namespace {

TEST(FuzzRegressions, EffectInputsReplay) { replayFuzzRegressions("effect", fuzz::effectEntry); }
TEST(FuzzRegressions, CubeInputsReplay) { replayFuzzRegressions("cube", fuzz::cubeEntry); }

TEST(FuzzRegressions, EntriesAcceptTheirSeeds) {
  const std::string effect = effectJson("seed", "copy.hlsl");
  fuzz::effectEntry(reinterpret_cast<const uint8_t*>(effect.data()), effect.size());
  const std::string cube = "TITLE \"seed\"\nLUT_3D_SIZE 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n";
  fuzz::cubeEntry(reinterpret_cast<const uint8_t*>(cube.data()), cube.size());
  const std::string junk = "{\"name\": 1e999}";
  fuzz::effectEntry(reinterpret_cast<const uint8_t*>(junk.data()), junk.size());
  fuzz::cubeEntry(reinterpret_cast<const uint8_t*>(junk.data()), junk.size());
}

}  // namespace
}  // namespace postfx::testing
