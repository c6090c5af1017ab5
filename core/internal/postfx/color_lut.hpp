// Colour lookup tables for the `lut` effect: the table as read from a file,
// the two file formats it is read from (Adobe/Resolve .cube text and the
// square-strip PNG of vkBasalt and ReShade), and the 2D texture layout its
// shader reads (docs/effects.md, "lut"). A LUT file is untrusted input: every
// refusal is a ParseError (FileNotFound, WrongExtension) naming the file and,
// for .cube, the line and column.
#pragma once

#include <array>
#include <cstdint>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/error.hpp"

namespace postfx {

struct ColorLut {
  uint32_t dimensions = 3;  // 3: a cube of size^3 entries; 1: three curves of `size` entries
  uint32_t size = 2;        // entries per axis
  // Input c maps to the grid by t = (c - domainMin) / (domainMax - domainMin),
  // clamped to [0, 1]; entry i of an axis sits at t = i / (size - 1).
  std::array<double, 3> domainMin{0, 0, 0};
  std::array<double, 3> domainMax{1, 1, 1};
  std::string title;        // .cube TITLE, else empty
  // Output colours, 3 per entry. 3D: entry (r, g, b) at index r + size·(g +
  // size·b), red fastest (the .cube order); 1D: entry k's three curve values.
  std::vector<double> rgb;
};

inline constexpr uint32_t kMinLutSize = 2;
inline constexpr uint32_t kMaxLut3DSize = 64;     // 64^3 entries, a 4096 x 65 texture
inline constexpr uint32_t kMaxLut1DSize = 65536;  // the Resolve format's bound
inline constexpr size_t kMaxLutFileBytes = size_t(32) << 20;

// The identity cube of size 2 (exact under either interpolation): the lut
// effect's table while its `file` parameter is empty.
ColorLut identityLut();

// Parses .cube text (`path` is for the messages only). Keywords before the
// data: TITLE "text", LUT_3D_SIZE N (2..64), LUT_1D_SIZE N (2..65536),
// DOMAIN_MIN r g b, DOMAIN_MAX r g b, and Resolve's LUT_1D_INPUT_RANGE /
// LUT_3D_INPUT_RANGE min max (the same domain on every channel); '#' starts a
// comment anywhere outside the title's quotes; blank lines, CR LF and a UTF-8
// BOM are accepted. Then exactly size^3 (3D) or size (1D) lines of three
// finite numbers. Refused, at path:line:col: an unknown or repeated keyword,
// a keyword after the data, both sizes, a size out of range or not an
// integer, a non-numeric or non-finite value, a line without exactly three
// values, data before any size, too many entries (at the first extra line),
// too few (at the last line), no size at all, domain min >= max (at the
// component of the keyword given last).
Result<ColorLut> parseCubeLut(const std::string& path, std::string_view text);

// A square-strip LUT image, width = N·N, height = N, N in [2, 64]: N tiles of
// N x N side by side; within a tile red grows along x and green along y
// (row 0 at the top), and the tile index is blue. `rgba` holds width·height
// pixels, 4 values each in [0, 1] (codes / maximum code: display-encoded
// values, not sRGB-decoded); alpha is ignored.
Result<ColorLut> lutFromStrip(const std::string& path, uint32_t width, uint32_t height, std::span<const double> rgba);

// Decodes a PNG strip (8 or 16 bits per channel) and checks its size from the
// header before decoding.
Result<ColorLut> decodePngStrip(const std::string& path, std::span<const uint8_t> bytes);

// Reads a LUT file by its extension (case-insensitive): .cube or .png; "" is
// identityLut(). A missing file, a non-regular file, another extension or a
// file over kMaxLutFileBytes is refused naming the path.
Result<ColorLut> loadColorLut(const std::string& path);

// The texture the lut shader reads (RGBA32F, row 0 first):
//   row 0, texel 0: (size, dimensions, width, 0)
//          texel 1: (scale.rgb, 0), texel 2: (offset.rgb, 0), with
//          t = saturate(c · scale + offset) (the domain mapping above);
//   3D: rows 1..size, width size·size: entry (r, g, b) at (r + size·b, 1 + g)
//       (the strip layout, one row down);
//   1D: width min(size, 4096) (at least 3), entry k at (k mod width,
//       1 + k div width).
struct LutTexture {
  uint32_t width = 0, height = 0;
  std::vector<float> rgba;
};
LutTexture lutTexture(const ColorLut& lut);

}  // namespace postfx
