// Device-level conventions on every backend: upload/download round trips,
// orientation (row 0 is the top row everywhere), sRGB round trip, odd sizes.
#include <gtest/gtest.h>

#include <cmath>

#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"
#include "postfx/support/test_images.hpp"

namespace postfx::testing {
namespace {

class DeviceTest : public ::testing::TestWithParam<std::string> {
 protected:
  TestBackend& backend() { return sharedBackend(GetParam()); }
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

const Format kFormats[] = {Format::RGBA8_UNORM, Format::RGBA8_SRGB, Format::RGBA16F, Format::RGBA32F};

TEST_P(DeviceTest, UploadDownloadIsBitExactForEveryFormat) {
  DebugMessageGuard guard(backend());
  for (Format f : kFormats) {
    Image in = encode(support::hdrRamp(67, 13, isFloat(f) ? 100.0 : 1.0), f);
    Image out = roundTrip(backend().device(), in);
    EXPECT_EQ(out.bytes, in.bytes) << toString(f);
  }
}

// A new texture reads as zero, never as whatever its memory held before (on
// Vulkan fresh device memory can hold the process's old data): checked after
// freeing a texture full of non-zero bytes of the same size, directly and
// through a pass that writes no pixel.
TEST_P(DeviceTest, NewTexturesReadAsZero) {
  DebugMessageGuard guard(backend());
  Device& device = backend().device();
  for (Format f : kFormats) {
    const TextureDesc desc{61, 37, f};
    Image full = encode(support::noise(desc.width, desc.height, 5), f);
    for (uint8_t& b : full.bytes) b |= 0x5A;
    auto before = device.createTexture(desc);
    ASSERT_TRUE(before.ok()) << before.error().describe();
    ASSERT_TRUE(device.upload(*before, full.bytes).ok());
    device.destroyTexture(*before);
    auto fresh = device.createTexture(desc);
    ASSERT_TRUE(fresh.ok()) << fresh.error().describe();
    std::vector<uint8_t> bytes(full.bytes.size(), 0xEE);
    const Status read = device.download(*fresh, bytes);
    ASSERT_TRUE(read.ok()) << read.error().describe();
    size_t nonZero = 0;
    for (uint8_t b : bytes) nonZero += b != 0;
    EXPECT_EQ(nonZero, 0u) << toString(f) << ": a new texture holds old bytes";
    device.destroyTexture(*fresh);

    const Image in = encode(support::photoLike(desc.width, desc.height), f);
    const Image out = runChain(device, testRegistry(), in, {{"discard_all", {}}}, f);
    nonZero = 0;
    for (uint8_t b : out.bytes) nonZero += b != 0;
    EXPECT_EQ(nonZero, 0u) << toString(f) << ": a pass that writes no pixel leaves zero";
  }
}

TEST_P(DeviceTest, CopyPassKeepsRowZeroOnTop) {
  DebugMessageGuard guard(backend());
  for (auto [w, h] : {std::pair{64u, 48u}, {1u, 1u}, {3u, 517u}, {517u, 3u}}) {
    Image in = encode(support::markedCorners(w, h), Format::RGBA8_UNORM);
    Image out = runChain(backend().device(), testRegistry(), in, {{"copy", {}}});
    ASSERT_EQ(out.bytes.size(), in.bytes.size());
    EXPECT_EQ(out.bytes, in.bytes) << w << "x" << h;
    // Top-left is red, top-right yellow in memory row 0.
    EXPECT_EQ(out.bytes[0], 255);
    EXPECT_EQ(out.bytes[1], 0);
  }
}

TEST_P(DeviceTest, TexcoordAndPositionAddressRowZero) {
  DebugMessageGuard guard(backend());
  const uint32_t w = 8, h = 4;
  Image in(w, h, Format::RGBA32F);
  Image out = runChain(backend().device(), testRegistry(), in, {{"uv_probe", {}}});
  ASSERT_EQ(out.format, Format::RGBA32F);
  const PixelsD p = decode(out);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      const double* c = p.at(x, y);
      EXPECT_NEAR(c[0], (x + 0.5) / w, 1e-6) << x << "," << y;
      EXPECT_NEAR(c[1], (y + 0.5) / h, 1e-6) << x << "," << y;
      EXPECT_EQ(c[2], x + 0.5);
      EXPECT_EQ(c[3], y + 0.5);
    }
}

TEST_P(DeviceTest, SrgbSurvivesACopyAndDecodesOnRead) {
  DebugMessageGuard guard(backend());
  Image in(256, 4, Format::RGBA8_SRGB);
  for (size_t i = 0; i < in.bytes.size(); ++i) in.bytes[i] = uint8_t((i / 4) % 256);
  Image same = runChain(backend().device(), testRegistry(), in, {{"copy", {}}});
  const Difference d = compare(same, in);
  std::cout << "  sRGB → sRGB copy: " << describe(d) << "\n";
  EXPECT_EQ(d.differingPixels, 0u);
  // Decoded into a float target: matches the sRGB curve.
  Image linear = runChain(backend().device(), testRegistry(), in, {{"copy", {}}}, Format::RGBA32F);
  const Difference dl = compare(linear, encode(decode(in), Format::RGBA32F));
  std::cout << "  sRGB → linear float (hardware decode vs the exact curve): " << describe(dl) << "\n";
  // Hardware decode is an approximation (llvmpipe: |err| ~1e-3 near 0.7), but
  // it must stay inside each code's bin: re-encoding gives the code back.
  EXPECT_EQ(encode(decode(linear), Format::RGBA8_SRGB).bytes, in.bytes);
}

TEST_P(DeviceTest, LinearSamplingAtTexelCentresIsACopy) {
  DebugMessageGuard guard(backend());
  Image in = encode(support::noise(33, 17), Format::RGBA8_UNORM);
  Image out = runChain(backend().device(), testRegistry(), in, {{"sampled_copy", {}}});
  EXPECT_EQ(out.bytes, in.bytes);
  Image doubled = runChain(backend().device(), testRegistry(), in, {{"sampled_copy", {{"gain", 2.0}}}});
  PixelsD expect = decode(in);
  for (double& v : expect.rgba) v *= 2.0;
  const Difference d = compare(doubled, encode(expect, Format::RGBA8_UNORM));
  std::cout << "  gain 2: " << describe(d) << "\n";
  EXPECT_LE(d.maxLsb, 1.0);
}

INSTANTIATE_TEST_SUITE_P(Backends, DeviceTest, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
