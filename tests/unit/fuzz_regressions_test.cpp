// Every input a fuzzer once crashed on, committed under
// fuzz/regressions/<target>/, replayed through the same entry point the fuzzer
// drives (fuzz/fuzz_entries.hpp). Under the normal build this checks that the
// fix holds; under the fuzz build's sanitizers it checks it precisely.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>
#include <vector>

#include "../fuzz/fuzz_entries.hpp"

namespace postfx::testing {
namespace {

namespace fs = std::filesystem;

size_t replay(const std::string& target, void (*entry)(const uint8_t*, size_t)) {
  const fs::path dir = fs::path(POSTFX_FUZZ_REGRESSIONS_DIR) / target;
  size_t n = 0;
  if (!fs::is_directory(dir)) return 0;
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(e.path().string());
    entry(bytes.data(), bytes.size());
    ++n;
  }
  std::cout << "  " << target << ": " << n << " regression input(s) replayed\n";
  return n;
}

TEST(FuzzRegressions, ImageInputsReplay) { replay("image", fuzz::imageEntry); }
TEST(FuzzRegressions, CliArgsInputsReplay) { replay("cli_args", fuzz::cliArgsEntry); }

}  // namespace
}  // namespace postfx::testing
