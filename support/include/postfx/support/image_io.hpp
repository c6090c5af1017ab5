// Image files: PNG and Radiance .hdr. Errors name the file (and, for a
// damaged .hdr, the row and byte where it broke); nothing is guessed.
//
// The kind of a file is decided by its content and must agree with its
// extension: a .png must start with the PNG signature, a .hdr with
// "#?RADIANCE" or "#?RGBE". A JPEG (or anything else) named .png is refused
// with ParseError naming what the content is not; an extension other than
// .png/.hdr is refused with WrongExtension before the file is read.
#pragma once

#include <cstdint>
#include <span>
#include <string>

#include "postfx/error.hpp"
#include "postfx/image.hpp"

namespace postfx::support {

// 8-bit PNG  → RGBA8_SRGB (PNGs hold display-encoded colour), or RGBA8_UNORM
//              when `srgb` is false.
// 16-bit PNG → RGBA32F holding the decoded values (sRGB → linear when `srgb`,
//              else code/65535). postfx has no RGBA16 UNORM format; RGBA32F
//              keeps every 16-bit code exactly (24-bit mantissa), where
//              RGBA16F's 11-bit mantissa would merge neighbouring codes.
// .hdr       → RGBA32F, linear, alpha 1 (strict decoder: a truncated file,
//              trailing bytes or corrupt scanlines are refused).
// Each side is limited to 16384 pixels, checked before pixels are allocated.
Result<Image> loadImage(const std::string& path, bool srgb = true);

// The same decoding from bytes in memory; `name` stands for the file in
// messages and its extension selects what the content must be.
Result<Image> decodeImage(std::span<const uint8_t> bytes, const std::string& name, bool srgb = true);

// Writes an 8-bit RGBA PNG. RGBA8 formats are written as stored; float
// formats are clamped to [0,1] and sRGB-encoded (they hold linear light).
// Every save writes a temporary file next to `path` and renames it over
// `path` when complete; a failed write leaves no partial file (details:
// the write and close errors are reported with the system's reason).
Status savePng(const std::string& path, const Image& image);

// Writes a 16-bit RGBA PNG: float formats clamped to [0,1] and sRGB-encoded,
// 8-bit formats widened (code × 257). Written like savePng.
Status savePng16(const std::string& path, const Image& image);

// Writes a Radiance .hdr (RGB, linear; alpha dropped) from a float image or
// from 8-bit values decoded to linear. Written like savePng.
Status saveHdr(const std::string& path, const Image& image);

}  // namespace postfx::support
