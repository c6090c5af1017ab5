// libFuzzer target: see fuzz_entries.hpp for what effectEntry drives.
#include "fuzz_entries.hpp"

extern "C" int LLVMFuzzerTestOneInput(const uint8_t* data, size_t size) {
  postfx::fuzz::effectEntry(data, size);
  return 0;
}
