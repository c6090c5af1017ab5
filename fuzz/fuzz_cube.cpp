// libFuzzer target: see fuzz_entries.hpp for what cubeEntry drives.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  postfx::fuzz::cubeEntry(data, size);
  return 0;
}
