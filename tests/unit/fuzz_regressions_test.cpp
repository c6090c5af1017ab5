// Every input a fuzzer once crashed on, committed under
// fuzz/regressions/<target>/, replayed through the same entry point the fuzzer
// drives (fuzz/fuzz_entries.hpp). Under the normal build this checks that the
// fix holds; under the fuzz build's sanitizers it checks it precisely.
#include "../fuzz/fuzz_entries.hpp"
#include "unit/fuzz_replay.hpp"

namespace postfx::testing {
namespace {

TEST(FuzzRegressions, ImageInputsReplay) { replayFuzzRegressions("image", fuzz::imageEntry); }
TEST(FuzzRegressions, CliArgsInputsReplay) { replayFuzzRegressions("cli_args", fuzz::cliArgsEntry); }

}  // namespace
}  // namespace postfx::testing
