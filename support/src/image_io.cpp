#include "postfx/support/image_io.hpp"

#include <stb_image.h>
#include <stb_image_write.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <memory>
#include <vector>

#include "atomic_file.hpp"
#include "png16_writer.hpp"
#include "postfx/color.hpp"
#include "radiance_hdr.hpp"

namespace postfx::support {
namespace {

constexpr uint32_t kMaxSide = 16384;
constexpr uint8_t kPngSignature[8] = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1a, '\n'};

std::string extensionOf(const std::string& path) {
  std::string ext = std::filesystem::path(path).extension().string();
  std::transform(ext.begin(), ext.end(), ext.begin(), [](unsigned char c) { return char(std::tolower(c)); });
  return ext;
}

Error parseError(const std::string& name, const std::string& what) {
  return makeError(ErrorCode::ParseError, "'" + name + "': " + what);
}

// What a file that is not the expected kind looks like, for the message.
std::string describeContent(std::span<const uint8_t> b) {
  auto starts = [&](std::initializer_list<uint8_t> m) { return b.size() >= m.size() && std::equal(m.begin(), m.end(), b.begin()); };
  if (b.empty()) return "the file is empty";
  if (starts({0xFF, 0xD8, 0xFF})) return "the content is a JPEG";
  if (starts({'G', 'I', 'F', '8'})) return "the content is a GIF";
  if (starts({'B', 'M'})) return "the content looks like a BMP";
  if (starts({0x89, 'P', 'N', 'G'})) return "the content is a PNG";
  if (detail::looksLikeRadiance(b)) return "the content is a Radiance .hdr";
  return "the content is not a known image";
}

uint32_t bigEndian32(const uint8_t* p) { return uint32_t(p[0]) << 24 | uint32_t(p[1]) << 16 | uint32_t(p[2]) << 8 | p[3]; }

Result<Image> decodePng(std::span<const uint8_t> bytes, const std::string& name, bool srgb) {
  // IHDR is the first chunk: check the size before stb allocates for it.
  if (bytes.size() < 33 || std::memcmp(bytes.data() + 12, "IHDR", 4) != 0)
    return parseError(name, "PNG has no IHDR chunk at byte 8 (truncated or corrupt)");
  const uint32_t w = bigEndian32(bytes.data() + 16), h = bigEndian32(bytes.data() + 20);
  if (w < 1 || h < 1 || w > kMaxSide || h > kMaxSide)
    return parseError(name, std::to_string(w) + "x" + std::to_string(h) + " is outside 1..16384 per side");
  const int len = int(std::min<size_t>(bytes.size(), size_t(INT32_MAX)));
  int sw = 0, sh = 0, n = 0;
  if (stbi_is_16_bit_from_memory(bytes.data(), len)) {
    std::unique_ptr<stbi_us, void (*)(void*)> data(stbi_load_16_from_memory(bytes.data(), len, &sw, &sh, &n, 4), stbi_image_free);
    if (!data) return parseError(name, stbi_failure_reason());
    Image img(uint32_t(sw), uint32_t(sh), Format::RGBA32F);
    float* out = reinterpret_cast<float*>(img.bytes.data());
    for (size_t i = 0; i < img.pixelCount() * 4; ++i) {
      const double v = data.get()[i] / 65535.0;
      out[i] = float(srgb && i % 4 != 3 ? srgbToLinear(v) : v);
    }
    return img;
  }
  std::unique_ptr<stbi_uc, void (*)(void*)> data(stbi_load_from_memory(bytes.data(), len, &sw, &sh, &n, 4), stbi_image_free);
  if (!data) return parseError(name, stbi_failure_reason());
  Image img(uint32_t(sw), uint32_t(sh), srgb ? Format::RGBA8_SRGB : Format::RGBA8_UNORM);
  std::memcpy(img.bytes.data(), data.get(), img.byteSize());
  return img;
}

void appendToVector(void* context, void* data, int size) {
  auto* out = static_cast<std::vector<uint8_t>*>(context);
  out->insert(out->end(), static_cast<uint8_t*>(data), static_cast<uint8_t*>(data) + size);
}

}  // namespace

Result<Image> decodeImage(std::span<const uint8_t> bytes, const std::string& name, bool srgb) {
  const std::string ext = extensionOf(name);
  if (ext != ".png" && ext != ".hdr")
    return makeError(ErrorCode::WrongExtension, "'" + name + "': expected a .png or .hdr image, got '" + ext + "'");
  const bool isPng = bytes.size() >= 8 && std::memcmp(bytes.data(), kPngSignature, 8) == 0;
  if (ext == ".png") {
    if (!isPng) return parseError(name, "named .png but " + describeContent(bytes) + " (no PNG signature); the content decides");
    return decodePng(bytes, name, srgb);
  }
  if (!detail::looksLikeRadiance(bytes))
    return parseError(name, "named .hdr but " + describeContent(bytes) + " (no #?RADIANCE signature); the content decides");
  return detail::decodeRadiance(bytes, name);
}

Result<Image> loadImage(const std::string& path, bool srgb) {
  const std::string ext = extensionOf(path);
  if (ext != ".png" && ext != ".hdr")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': expected a .png or .hdr image, got '" + ext + "'");
  std::error_code ec;
  if (!std::filesystem::exists(path, ec)) return makeError(ErrorCode::FileNotFound, "'" + path + "' does not exist");
  if (!std::filesystem::is_regular_file(path, ec))
    return makeError(ErrorCode::InvalidArgument, "'" + path + "' is not a regular file");
  std::ifstream in(path, std::ios::binary);
  std::vector<uint8_t> bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  if (in.bad()) return makeError(ErrorCode::InvalidArgument, "'" + path + "' cannot be read");
  return decodeImage(bytes, path, srgb);
}

Status savePng(const std::string& path, const Image& image) {
  if (extensionOf(path) != ".png")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': output images are written as .png");
  Image eightBit = image;
  if (isFloat(image.format)) eightBit = encode(decode(image), Format::RGBA8_SRGB);
  std::vector<uint8_t> file;
  if (!stbi_write_png_to_func(appendToVector, &file, int(image.width), int(image.height), 4, eightBit.bytes.data(),
                              int(image.width * 4)))
    return makeError(ErrorCode::InvalidArgument, "cannot encode '" + path + "' as PNG");
  return detail::writeFileAtomically(path, file);
}

Status savePng16(const std::string& path, const Image& image) {
  if (extensionOf(path) != ".png")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': output images are written as .png");
  std::vector<uint16_t> codes(image.pixelCount() * 4);
  if (isFloat(image.format)) {
    const PixelsD p = decode(image);
    for (size_t i = 0; i < codes.size(); ++i) {
      const double v = std::clamp(p.rgba[i], 0.0, 1.0);
      codes[i] = uint16_t(std::lround((i % 4 == 3 ? v : linearToSrgb(v)) * 65535.0));
    }
  } else {
    for (size_t i = 0; i < codes.size(); ++i) codes[i] = uint16_t(image.bytes[i] * 257u);
  }
  auto file = detail::encodePng16(image.width, image.height, codes);
  if (!file) return makeError(ErrorCode::InvalidArgument, "cannot encode '" + path + "' as PNG");
  return detail::writeFileAtomically(path, *file);
}

Status saveHdr(const std::string& path, const Image& image) {
  if (extensionOf(path) != ".hdr")
    return makeError(ErrorCode::WrongExtension, "'" + path + "': Radiance images are written as .hdr");
  const PixelsD p = decode(image);
  std::vector<float> rgb(image.pixelCount() * 3);
  for (size_t i = 0; i < image.pixelCount(); ++i)
    for (int c = 0; c < 3; ++c) rgb[i * 3 + c] = float(p.rgba[i * 4 + c]);
  std::vector<uint8_t> file;
  if (!stbi_write_hdr_to_func(appendToVector, &file, int(image.width), int(image.height), 3, rgb.data()))
    return makeError(ErrorCode::InvalidArgument, "cannot encode '" + path + "' as Radiance .hdr");
  return detail::writeFileAtomically(path, file);
}

}  // namespace postfx::support
