// Image files a user hands the tools: every damaged or mislabelled file is
// refused with a message naming it (and where it broke), never decoded into
// a plausible image; 16-bit PNGs keep their precision; writes are complete or
// absent.
#include <gtest/gtest.h>
#include <stb_image.h>
#include <stb_image_write.h>

#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <random>

#include "postfx/color.hpp"
#include "postfx/support/image_io.hpp"
#include "postfx/support/test_images.hpp"
#include "support/bad_input_rows.hpp"

namespace postfx::testing {
namespace {

namespace fs = std::filesystem;

fs::path workDir() {
  const fs::path d = fs::temp_directory_path() / ("postfx_image_io_" + std::to_string(::getpid()));
  fs::create_directories(d);
  return d;
}

std::vector<uint8_t> readAll(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

std::vector<uint8_t> stbHdrBytes(uint32_t w, uint32_t h) {
  const fs::path p = workDir() / "source.hdr";
  EXPECT_TRUE(support::saveHdr(p.string(), encode(support::hdrRamp(w, h, 4.0), Format::RGBA32F)).ok());
  return readAll(p);
}

size_t headerEnd(const std::vector<uint8_t>& hdr) {
  const std::string text(hdr.begin(), hdr.begin() + std::min<size_t>(hdr.size(), 256));
  return text.find("+X ") + text.substr(text.find("+X ")).find('\n') + 1;
}

// One damaged or mislabelled file: refused with an error naming the file
// and containing `needle` (where it broke, or what it really is).
struct BadFile {
  std::string what;    // the case, in docs/testing.md's bad-input table
  std::string name;    // the file name the error must give
  std::string needle;
  ErrorCode code;              // the error asked for
  std::function<Error()> run;  // the error postfx gave; message empty when it accepted
};

Error decodeError(const std::vector<uint8_t>& bytes, const std::string& name) {
  auto r = support::decodeImage(bytes, name);
  if (r.ok()) return makeError(ErrorCode::InvalidArgument, "");  // accepted: the test fails on the empty message
  return r.error();
}

TEST(ImageFiles, HdrWrittenByStbStillLoadsExactly) {
  // The strict decoder must give the same floats as stb_image's lenient one
  // on a good file (flat scanlines for width 4, run-length for 64).
  for (const uint32_t w : {4u, 64u}) {
    const auto bytes = stbHdrBytes(w, 16);
    auto img = support::decodeImage(bytes, "ramp.hdr");
    ASSERT_TRUE(img.ok()) << img.error().describe();
    int sw = 0, sh = 0, n = 0;
    float* ref = stbi_loadf_from_memory(bytes.data(), int(bytes.size()), &sw, &sh, &n, 4);
    ASSERT_NE(ref, nullptr);
    ASSERT_EQ(img->byteSize(), size_t(sw) * sh * 16);
    EXPECT_EQ(std::memcmp(img->bytes.data(), ref, img->byteSize()), 0) << "width " << w;
    stbi_image_free(ref);
  }
}

std::vector<uint8_t> jpegBytes() {
  std::vector<uint8_t> jpeg;
  const Image src = encode(support::gradient(8, 8), Format::RGBA8_SRGB);
  stbi_write_jpg_to_func([](void* c, void* d, int n) {
    auto* v = static_cast<std::vector<uint8_t>*>(c);
    v->insert(v->end(), static_cast<uint8_t*>(d), static_cast<uint8_t*>(d) + n);
  }, &jpeg, 8, 8, 4, src.bytes.data(), 90);
  return jpeg;
}

std::vector<BadFile> badFiles() {
  std::vector<BadFile> out;
  out.push_back({".hdr, valid header, random data", "random.hdr", "row 0", ErrorCode::ParseError, [] {
                   auto bytes = stbHdrBytes(64, 16);
                   std::mt19937 rng(12);
                   for (size_t i = headerEnd(bytes); i < bytes.size(); ++i) bytes[i] = uint8_t(rng());
                   return decodeError(bytes, "random.hdr");
                 }});
  out.push_back({".hdr cut at 60 %", "cut.hdr", "truncated", ErrorCode::ParseError, [] {
                   auto bytes = stbHdrBytes(64, 128);
                   bytes.resize(headerEnd(bytes) + (bytes.size() - headerEnd(bytes)) * 6 / 10);
                   return decodeError(bytes, "cut.hdr");
                 }});
  out.push_back({".hdr too short for its size (refused before allocating)", "short.hdr", "truncated", ErrorCode::ParseError, [] {
                   auto bytes = stbHdrBytes(64, 128);
                   bytes.resize(headerEnd(bytes) + 10);
                   return decodeError(bytes, "short.hdr");
                 }});
  out.push_back({".hdr with trailing bytes", "long.hdr", "3 byte(s) after the last scanline", ErrorCode::ParseError, [] {
                   auto bytes = stbHdrBytes(16, 4);
                   bytes.insert(bytes.end(), {1, 2, 3});
                   return decodeError(bytes, "long.hdr");
                 }});
  out.push_back({"JPEG named .png", "photo.png", "JPEG", ErrorCode::ParseError, [] { return decodeError(jpegBytes(), "photo.png"); }});
  out.push_back({"PNG named .hdr", "real.hdr", "is a PNG", ErrorCode::ParseError, [] {
                   const fs::path png = workDir() / "real.png";
                   EXPECT_TRUE(support::savePng(png.string(), encode(support::gradient(8, 8), Format::RGBA8_SRGB)).ok());
                   return decodeError(readAll(png), "real.hdr");
                 }});
  out.push_back({"Radiance file named .png", "light.png", "Radiance", ErrorCode::ParseError, [] { return decodeError(stbHdrBytes(8, 2), "light.png"); }});
  out.push_back({"empty .png", "empty.png", "empty", ErrorCode::ParseError, [] { return decodeError({}, "empty.png"); }});
  out.push_back({"PNG header, then nothing", "stub.png", "stub.png", ErrorCode::ParseError, [] {
                   const std::vector<uint8_t> sig = {0x89, 'P', 'N', 'G', '\r', '\n', 0x1A, '\n', 0, 0, 0, 13, 'I', 'H', 'D', 'R'};
                   return decodeError(sig, "stub.png");
                 }});
  out.push_back({"saving to a link to /dev/full", "full.png", "No space left on device", ErrorCode::InvalidArgument, [] {
                   const fs::path link = workDir() / "full.png";
                   fs::remove(link);
                   fs::create_symlink("/dev/full", link);
                   auto s = support::savePng(link.string(), encode(support::gradient(8, 8), Format::RGBA8_SRGB));
                   EXPECT_TRUE(fs::is_character_file("/dev/full")) << "the device was replaced";
                   return s.ok() ? makeError(ErrorCode::InvalidArgument, "") : s.error();
                 }});
  return out;
}

TEST(ImageFiles, DamagedOrMislabelledFilesAreRefused) {
  std::vector<BadInputRow> rows;
  for (const BadFile& c : badFiles()) {
    SCOPED_TRACE(c.what);
    const Error e = c.run();
    ASSERT_FALSE(e.message.empty()) << c.what << ": accepted";
    std::cout << "  " << c.what << ": " << e.describe() << "\n";
    EXPECT_NE(e.message.find(c.name), std::string::npos) << e.message;
    EXPECT_NE(e.message.find(c.needle), std::string::npos) << e.message;
    EXPECT_EQ(e.code, c.code) << e.describe();
    rows.push_back({"image file", c.what, toString(c.code), replaceAll(e.describe(), workDir().string(), "DIR")});
  }
  EXPECT_TRUE(writeBadInputRows("image", rows));
}

TEST(ImageFiles, SixteenBitPngKeepsItsPrecision) {
  // 0x40FF: an 8-bit loader (v >> 8) reads 64 where the value is 64.74/255.
  const uint16_t code = 0x40FF, neighbour = 0x4100;
  Image src(4, 2, Format::RGBA32F);
  const fs::path p = workDir() / "deep.png";
  {
    PixelsD px{4, 2, std::vector<double>(32)};
    for (size_t i = 0; i < 32; ++i)
      px.rgba[i] = i % 4 == 3 ? 1.0 : srgbToLinear((i < 16 ? code : neighbour) / 65535.0);
    ASSERT_TRUE(support::savePng16(p.string(), encode(px, Format::RGBA32F)).ok());
  }
  auto img = support::loadImage(p.string());
  ASSERT_TRUE(img.ok()) << img.error().describe();
  EXPECT_EQ(img->format, Format::RGBA32F);
  const PixelsD got = decode(*img);
  const double want = srgbToLinear(code / 65535.0), next = srgbToLinear(neighbour / 65535.0);
  std::cout << "  0x40FF read as " << got.rgba[0] << " (exact " << want << ", next code " << next << ")\n";
  // float holds the decoded value to its 24-bit mantissa; a code step here is ~3e-6.
  EXPECT_NEAR(got.rgba[0], want, 1e-7);
  EXPECT_NEAR(got.rgba[16], next, 1e-7);
  EXPECT_NE(float(got.rgba[0]), float(got.rgba[16]));
  auto unorm = support::loadImage(p.string(), false);
  ASSERT_TRUE(unorm.ok());
  EXPECT_NEAR(decode(*unorm).rgba[0], code / 65535.0, 1e-7);
}

TEST(ImageFiles, WritesLeaveNoTemporaryFiles) {
  const fs::path dir = workDir() / "clean";
  fs::remove_all(dir);
  fs::create_directories(dir);
  ASSERT_TRUE(support::savePng((dir / "a.png").string(), encode(support::gradient(8, 8), Format::RGBA8_SRGB)).ok());
  ASSERT_TRUE(support::saveHdr((dir / "a.hdr").string(), encode(support::gradient(8, 8), Format::RGBA32F)).ok());
  size_t n = 0;
  for ([[maybe_unused]] const auto& e : fs::directory_iterator(dir)) ++n;
  EXPECT_EQ(n, 2u);
}

}  // namespace
}  // namespace postfx::testing
