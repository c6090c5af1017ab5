#include <cstdlib>
#include <span>

#include "fuzz_entries.hpp"
#include "postfx/support/image_io.hpp"

namespace postfx::fuzz {

void imageEntry(const uint8_t* data, size_t size) {
  for (const char* name : {"fuzz.png", "fuzz.hdr"}) {
    auto img = support::decodeImage(std::span<const uint8_t>(data, size), name);
    // A decoded image must be whole: the size its header promised.
    if (img && img->bytes.size() != img->byteSize()) std::abort();
  }
}

}  // namespace postfx::fuzz
