// Replays every input committed under fuzz/regressions/<target>/ through the
// entry point its fuzzer drives (fuzz/fuzz_entries.hpp); returns how many.
// The entry aborts on a finding, so a regression that comes back kills the test.
#pragma once

#include <gtest/gtest.h>

#include <cstdint>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <iterator>
#include <string>
#include <vector>

namespace postfx::testing {

inline size_t replayFuzzRegressions(const std::string& target, void (*entry)(const uint8_t*, size_t)) {
  namespace fs = std::filesystem;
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

}  // namespace postfx::testing
