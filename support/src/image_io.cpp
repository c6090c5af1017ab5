#include "postfx/support/image_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cstring>
#include <filesystem>
#include <memory>
#include <vector>

#include "postfx/color.hpp"

namespace postfx::support {
namespace {

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

}  // namespace

Result<Image> loadImage(const std::string& path, bool srgb) {
  const std::string ext = extensionOf(path);
  if (ext != ".png" && ext != ".hdr")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': expected a .png or .hdr image, got '" + ext + "'");
  if (!std::filesystem::exists(path)) return makeError(ErrorCode::FileNotFound, "'" + path + "' does not exist");
  int w = 0, h = 0, n = 0;
  if (ext == ".hdr") {
    std::unique_ptr<float, void (*)(void*)> data(stbi_loadf(path.c_str(), &w, &h, &n, 4), stbi_image_free);
    if (!data) return makeError(ErrorCode::ParseError, "'" + path + "': " + stbi_failure_reason(), {path, 0, 0});
    Image img(uint32_t(w), uint32_t(h), Format::RGBA32F);
    std::memcpy(img.bytes.data(), data.get(), img.byteSize());
    return img;
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load(path.c_str(), &w, &h, &n, 4), stbi_image_free);
  if (!data) return makeError(ErrorCode::ParseError, "'" + path + "': " + stbi_failure_reason(), {path, 0, 0});
  Image img(uint32_t(w), uint32_t(h), srgb ? Format::RGBA8_SRGB : Format::RGBA8_UNORM);
  std::memcpy(img.bytes.data(), data.get(), img.byteSize());
  return img;
}

Status savePng(const std::string& path, const Image& image) {
  if (extensionOf(path) != ".png")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': output images are written as .png");
  Image eightBit = image;
  if (isFloat(image.format)) eightBit = encode(decode(image), Format::RGBA8_SRGB);
  if (!stbi_write_png(path.c_str(), int(image.width), int(image.height), 4, eightBit.bytes.data(),
                      int(image.width * 4)))
    return makeError(ErrorCode::InvalidArgument, "cannot write '" + path + "'");
  return okStatus();
}

Status saveHdr(const std::string& path, const Image& image) {
  if (extensionOf(path) != ".hdr")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': Radiance images are written as .hdr");
  const PixelsD p = decode(image);
  std::vector<float> rgb(image.pixelCount() * 3);
  for (size_t i = 0; i < image.pixelCount(); ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = float(p.rgba[i * 4 + c]);
  if (!stbi_write_hdr(path.c_str(), int(image.width), int(image.height), 3, rgb.data()))
    return makeError(ErrorCode::InvalidArgument, "cannot write '" + path + "'");
  return okStatus();
}

}  // namespace postfx::support
