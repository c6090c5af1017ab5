// A strict Radiance .hdr (RGBE) decoder: every byte of the file is accounted
// for, so a truncated file, a file with trailing bytes, or random data after a
// valid header is refused instead of decoded into a plausible image.
//
// Accepted: the "#?RADIANCE" / "#?RGBE" signature, FORMAT=32-bit_rle_rgbe (or
// no FORMAT line), the standard orientation "-Y H +X W", and scanlines that are
//   - new-style run-length encoded (2 2 hi lo, four component planes), or
//   - flat RGBE pixels, but only for widths outside 8..32767 (the widths for
//     which the run-length encoding cannot be used; every common writer, this
//     project's included, encodes the others).
// Refused (ParseError, message "NAME: row R (byte B): what"): anything else.
// Sizes: each side 1..16384; the header's size must be payable by the bytes
// that follow before any pixel memory is allocated.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>
#include <string>

#include "postfx/error.hpp"
#include "postfx/image.hpp"

namespace postfx::support::detail {

bool looksLikeRadiance(std::span<const uint8_t> bytes);

// RGBA32F, linear, alpha 1.
Result<Image> decodeRadiance(std::span<const uint8_t> bytes, const std::string& name);

}  // namespace postfx::support::detail
