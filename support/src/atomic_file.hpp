// Writing a file so that it is either complete or not there: the bytes go to
// a temporary file in the destination's folder, which is renamed over the
// destination only after every write, the flush and the close succeeded. A
// failed write removes the temporary and leaves any previous file untouched.
//
// A destination that exists and is not a regular file (a device such as
// /dev/null or /dev/full, a FIFO) cannot be replaced by a rename; it is
// written in place, with every write and the close checked. A symlink is
// followed: its target is replaced, the link stays.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "postfx/error.hpp"

namespace postfx::support::detail {

// Errors (InvalidArgument) name the path and the system's reason
// ("cannot write 'x.png': No space left on device").
Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes);

}  // namespace postfx::support::detail
