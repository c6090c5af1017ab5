// Colour LUTs: the identity table, reading a LUT file by its extension, and
// the texture layout the lut shader reads (color_lut.hpp).
#include "postfx/color_lut.hpp"

#include <algorithm>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace postfx {
namespace fs = std::filesystem;

ColorLut identityLut() {
  ColorLut lut;
  lut.dimensions = 3;
  lut.size = 2;
  for (uint32_t b = 0; b < 2; ++b)
    for (uint32_t g = 0; g < 2; ++g)
      for (uint32_t r = 0; r < 2; ++r) lut.rgb.insert(lut.rgb.end(), {double(r), double(g), double(b)});
  return lut;
}

Result<ColorLut> loadColorLut(const std::string& path) {
  if (path.empty()) return identityLut();
  std::string ext = fs::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  if (ext != ".cube" && ext != ".png")
    return makeError(ErrorCode::WrongExtension, "LUT file '" + path + "': expected a .cube or .png file");
  std::error_code ec;
  if (!fs::is_regular_file(path, ec) || ec)
    return makeError(ErrorCode::FileNotFound, "LUT file '" + path + "' does not exist or is not a regular file");
  const auto bytes = fs::file_size(path, ec);
  if (ec || bytes > kMaxLutFileBytes)
    return makeError(ErrorCode::InvalidArgument, "LUT file '" + path + "' is " + std::to_string(bytes) +
                                                     " bytes (at most " + std::to_string(kMaxLutFileBytes) + ")");
  std::ifstream in(path, std::ios::binary);
  std::ostringstream text;
  text << in.rdbuf();
  if (!in || in.bad()) return makeError(ErrorCode::FileNotFound, "cannot read LUT file '" + path + "'");
  const std::string content = text.str();
  if (ext == ".cube") return parseCubeLut(path, content);
  return decodePngStrip(path, std::span(reinterpret_cast<const uint8_t*>(content.data()), content.size()));
}

LutTexture lutTexture(const ColorLut& lut) {
  LutTexture t;
  const uint32_t n = lut.size;
  const uint32_t rows = lut.dimensions == 3 ? n : 0;
  if (lut.dimensions == 3) {
    t.width = n * n;
    t.height = 1 + rows;
  } else {
    t.width = std::max<uint32_t>(3, std::min<uint32_t>(n, 4096));
    t.height = 1 + (n + t.width - 1) / t.width;
  }
  t.rgba.assign(size_t(t.width) * t.height * 4, 0.0f);
  auto texel = [&](uint32_t x, uint32_t y) { return &t.rgba[(size_t(y) * t.width + x) * 4]; };
  float* meta = texel(0, 0);
  meta[0] = float(n), meta[1] = float(lut.dimensions), meta[2] = float(t.width);
  for (size_t c = 0; c < 3; ++c) {
    // t = (x - min) / (max - min) = x · scale + offset.
    const double scale = 1.0 / (lut.domainMax[c] - lut.domainMin[c]);
    texel(1, 0)[c] = float(scale);
    texel(2, 0)[c] = float(-lut.domainMin[c] * scale);
  }
  const size_t entries = lut.rgb.size() / 3;
  for (size_t k = 0; k < entries; ++k) {
    uint32_t x = 0, y = 0;
    if (lut.dimensions == 3) {
      const uint32_t r = uint32_t(k % n), g = uint32_t(k / n % n), b = uint32_t(k / (size_t(n) * n));
      x = r + n * b, y = 1 + g;
    } else {
      x = uint32_t(k % t.width), y = 1 + uint32_t(k / t.width);
    }
    float* e = texel(x, y);
    e[0] = float(lut.rgb[k * 3]), e[1] = float(lut.rgb[k * 3 + 1]), e[2] = float(lut.rgb[k * 3 + 2]), e[3] = 1.0f;
  }
  return t;
}

}  // namespace postfx
