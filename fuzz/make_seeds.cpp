// Writes the generated part of the seed corpora: small images of every kind
// the image decoder reads (8- and 16-bit PNG, run-length and flat .hdr) into
// DIR/image, argument lists (NUL-separated) into DIR/cli_args, and LUT files
// (3D and 1D .cube, a PNG strip) into DIR/cube.
// Usage: fuzz_make_seeds DIR
#include <filesystem>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "postfx/support/image_io.hpp"
#include "postfx/support/test_images.hpp"

using namespace postfx;

int main(int argc, char** argv) {
  if (argc != 2) {
    std::cerr << "usage: fuzz_make_seeds DIR\n";
    return 2;
  }
  const std::filesystem::path dir = argv[1];
  std::filesystem::create_directories(dir / "image");
  std::filesystem::create_directories(dir / "cli_args");
  std::filesystem::create_directories(dir / "cube");
  const auto img = [&](const std::string& name) { return (dir / "image" / name).string(); };
  bool ok = support::savePng(img("gradient8.png"), encode(support::gradient(8, 8), Format::RGBA8_SRGB)).ok();
  ok = ok && support::savePng(img("noise12.png"), encode(support::noise(12, 12), Format::RGBA8_SRGB)).ok();
  ok = ok && support::savePng16(img("deep4.png"), encode(support::gradient(4, 4), Format::RGBA32F)).ok();
  ok = ok && support::saveHdr(img("ramp_rle.hdr"), encode(support::hdrRamp(16, 4, 4.0), Format::RGBA32F)).ok();
  ok = ok && support::saveHdr(img("ramp_flat.hdr"), encode(support::hdrRamp(4, 2, 4.0), Format::RGBA32F)).ok();
  const std::vector<std::vector<std::string>> argLists = {
      {"apply", "--backend", "gl", "--effect", "sepia:method=yiq", "in.png", "out.png"},
      {"apply", "--effect", "vignette:strength=0.5:radius=0.8", "--format", "rgba16f", "in.hdr", "out.png"},
      {"plan", "--size", "320x240", "--input-format", "rgba8_srgb", "--no-fuse", "--no-cull", "--effect", "bloom"},
      {"list", "--effects-dir", "tests/effects"},
      {"apply", "--effect", "canny:low_threshold=0.1:high_threshold=0.4", "--effect", "x.pfx", "a.png", "b.png"},
      {"help"},
  };
  for (size_t i = 0; i < argLists.size(); ++i) {
    std::ofstream out(dir / "cli_args" / ("args" + std::to_string(i)), std::ios::binary);
    for (size_t k = 0; k < argLists[i].size(); ++k) {
      if (k) out.put('\0');
      out << argLists[i][k];
    }
  }
  const auto text = [&](const std::string& name, const std::string& body) {
    std::ofstream(dir / "cube" / name, std::ios::binary) << body;
  };
  text("identity2.cube", "# identity\nTITLE \"seed\"\nLUT_3D_SIZE 2\nDOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 1 1\n"
                         "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n1 1 1\n");
  text("curve3.cube", "LUT_1D_SIZE 3\nLUT_1D_INPUT_RANGE 0 2\n0 0 0\n0.25 0.5 0.75\n1 1 1\n");
  // A 2-entry PNG strip: 4 x 2 pixels, red along x in a tile, green down, blue by tile.
  PixelsD strip = support::gradient(4, 2);
  for (uint32_t y = 0; y < 2; ++y)
    for (uint32_t x = 0; x < 4; ++x) {
      double* p = strip.at(x, y);
      p[0] = x % 2, p[1] = y, p[2] = x / 2, p[3] = 1.0;
    }
  ok = ok && support::savePng((dir / "cube" / "strip2.png").string(), encode(strip, Format::RGBA8_SRGB)).ok();
  if (!ok) std::cerr << "fuzz_make_seeds: an image could not be written\n";
  return ok ? 0 : 1;
}
