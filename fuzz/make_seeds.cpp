// Writes the generated part of the seed corpora: small images of every kind
// the image decoder reads (8- and 16-bit PNG, run-length and flat .hdr) into
// DIR/image, and argument lists (NUL-separated) into DIR/cli_args.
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
  if (!ok) std::cerr << "fuzz_make_seeds: an image could not be written\n";
  return ok ? 0 : 1;
}
