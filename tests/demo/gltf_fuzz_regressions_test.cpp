// Every glTF input a fuzzer once crashed on (fuzz/regressions/gltf/), replayed
// through the fuzzer's own entry point (fuzz/fuzz_entries.hpp): it must
// return, whatever loadGltf answers.
#include <gtest/gtest.h>
#include <unistd.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <vector>

#include "../fuzz/fuzz_entries.hpp"

namespace {

namespace fs = std::filesystem;

TEST(FuzzRegressions, GltfInputsReplay) {
  const fs::path work = fs::temp_directory_path() / ("postfx_gltf_replay_" + std::to_string(::getpid()));
  fs::create_directories(work);
  ::setenv("POSTFX_FUZZ_GLTF_DIR", work.c_str(), 1);
  size_t n = 0;
  const fs::path dir = fs::path(POSTFX_FUZZ_REGRESSIONS_DIR) / "gltf";
  for (const auto& e : fs::directory_iterator(dir)) {
    if (!e.is_regular_file() || e.path().filename() == "README.md") continue;
    std::ifstream in(e.path(), std::ios::binary);
    const std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    SCOPED_TRACE(e.path().string());
    postfx::fuzz::gltfEntry(bytes.data(), bytes.size());
    ++n;
  }
  std::cout << "  gltf: " << n << " regression input(s) replayed\n";
  fs::remove_all(work);
}

}  // namespace
