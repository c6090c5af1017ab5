// postfx_vs_vkbasalt: the image side of tools/vs_vkbasalt.sh (which runs the
// demo under Xvfb through postfx and through vkBasalt's layer). Subcommands:
//   xwd SCREEN OUT.png               the Xvfb -fbdir screen dump as a PNG
//   cube OUT.cube                    the test LUT both sides load
//   spec EFFECT CUBE                 the matched postfx --effect argument (exit 3: postfx has none)
//   conf EFFECT CUBE OUT.conf        the matched vkBasalt.conf
//   expect EFFECT                    "yes", or why the two should not match
//   reference postfx|vkbasalt EFFECT IN.png OUT.png
//                                    the CPU reference in postfx's convention, or the model of
//                                    vkBasalt's variant, applied to the captured untouched frame
//                                    (exit 3: not modelled)
//   compare A.png B.png              "PSNR MAX OVER2" over R, G, B in 8-bit codes (PSNR "inf" if
//                                    equal; OVER2: the percentage of values more than 2 codes apart)
//   strip OUT.png X Y W H ITEM...    the W x H crop at (X, Y) of each ITEM side by side; an ITEM
//                                    "diff:A.png:B.png" is |A - B| x 8
// Exit 1 on a bad file (the message names it), 2 on bad arguments.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <iostream>
#include <string>
#include <vector>

#include "postfx/support/image_io.hpp"
#include "vkbasalt/vkbasalt_models.hpp"
#include "vkbasalt/xwd_image.hpp"

using namespace postfx;

namespace {

int usage(const std::string& why) {
  std::cerr << "postfx_vs_vkbasalt: " << why << " (see the header of tests/vkbasalt/vs_vkbasalt_main.cpp)\n";
  return 2;
}

int fail(const Error& e) {
  std::cerr << "postfx_vs_vkbasalt: " << e.describe() << "\n";
  return 1;
}

std::string substitute(std::string text, const std::string& cube) {
  for (size_t at; (at = text.find("{cube}")) != std::string::npos;) text.replace(at, 6, cube);
  return text;
}

// 8-bit RGBA bytes of a PNG as stored (no decoding).
Result<Image> loadBytes(const std::string& path) {
  auto img = support::loadImage(path, true);
  if (!img) return img.error();
  if (img->format != Format::RGBA8_SRGB)
    return makeError(ErrorCode::InvalidArgument, "'" + path + "': expected an 8-bit PNG");
  return img;
}

int compare(const std::string& a, const std::string& b) {
  auto x = loadBytes(a);
  if (!x) return fail(x.error());
  auto y = loadBytes(b);
  if (!y) return fail(y.error());
  if (x->width != y->width || x->height != y->height)
    return fail(makeError(ErrorCode::InvalidArgument, "'" + a + "' and '" + b + "' differ in size"));
  double sq = 0;
  int mx = 0;
  size_t over2 = 0;
  for (size_t i = 0; i < x->bytes.size(); ++i) {
    if (i % 4 == 3) continue;
    const int d = std::abs(int(x->bytes[i]) - int(y->bytes[i]));
    sq += double(d) * d;
    mx = std::max(mx, d);
    over2 += d > 2;
  }
  const double values = double(x->pixelCount()) * 3, mse = sq / values;
  if (mse == 0) std::printf("inf %d %.3f\n", mx, 0.0);
  else std::printf("%.2f %d %.3f\n", 10.0 * std::log10(255.0 * 255.0 / mse), mx, 100.0 * double(over2) / values);
  return 0;
}

int strip(int argc, char** argv) {
  if (argc < 8) return usage("strip OUT.png X Y W H ITEM...");
  const uint32_t x0 = uint32_t(std::stoul(argv[3])), y0 = uint32_t(std::stoul(argv[4]));
  const uint32_t w = uint32_t(std::stoul(argv[5])), h = uint32_t(std::stoul(argv[6]));
  const uint32_t gap = 4, n = uint32_t(argc - 7);
  Image out(n * w + (n - 1) * gap, h, Format::RGBA8_SRGB);
  std::fill(out.bytes.begin(), out.bytes.end(), uint8_t(255));
  for (uint32_t k = 0; k < n; ++k) {
    std::string item = argv[7 + k];
    Image a, b;
    const bool diff = item.rfind("diff:", 0) == 0;
    const std::string first = diff ? item.substr(5, item.find(':', 5) - 5) : item;
    auto ia = loadBytes(first);
    if (!ia) return fail(ia.error());
    a = *ia;
    if (diff) {
      auto ib = loadBytes(item.substr(item.find(':', 5) + 1));
      if (!ib) return fail(ib.error());
      b = *ib;
    }
    if (x0 + w > a.width || y0 + h > a.height || (diff && (b.width != a.width || b.height != a.height)))
      return fail(makeError(ErrorCode::InvalidArgument, "'" + item + "': the crop is outside the image"));
    for (uint32_t y = 0; y < h; ++y)
      for (uint32_t x = 0; x < w; ++x) {
        const size_t s = (size_t(y0 + y) * a.width + x0 + x) * 4, o = (size_t(y) * out.width + k * (w + gap) + x) * 4;
        for (int c = 0; c < 3; ++c)
          out.bytes[o + c] = diff ? uint8_t(std::min(255, 8 * std::abs(int(a.bytes[s + c]) - int(b.bytes[s + c]))))
                                  : a.bytes[s + c];
      }
  }
  if (auto s = support::savePng(argv[2], out); !s) return fail(s.error());
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc < 2) return usage("no subcommand");
  const std::string cmd = argv[1];
  const auto effect = [&](int i) -> const vkbasalt::EffectMatch* {
    return argc > i ? vkbasalt::findEffect(argv[i]) : nullptr;
  };
  if (cmd == "xwd" && argc == 4) {
    auto img = vkbasalt::loadXwd(argv[2]);
    if (!img) return fail(img.error());
    if (auto s = support::savePng(argv[3], *img); !s) return fail(s.error());
    return 0;
  }
  if (cmd == "cube" && argc == 3) {
    std::ofstream f(argv[2]);
    f << vkbasalt::testLutCube();
    return f ? 0 : fail(makeError(ErrorCode::FileNotFound, std::string("'") + argv[2] + "': cannot be written"));
  }
  if ((cmd == "spec" && argc == 4) || (cmd == "conf" && argc == 5) || (cmd == "expect" && argc == 3)) {
    const vkbasalt::EffectMatch* e = effect(2);
    if (!e) return usage(std::string("unknown effect '") + argv[2] + "'");
    if (cmd == "expect") {
      std::printf("%s\n", e->shouldMatch.c_str());
      return 0;
    }
    if (cmd == "spec") {
      std::printf("%s\n", substitute(e->postfxSpec, argv[3]).c_str());
      return 0;
    }
    std::ofstream f(argv[4]);
    f << "# generated by postfx_vs_vkbasalt conf " << e->name << "\neffects = " << e->name
      << "\nenableOnLaunch = True\ntoggleKey = Home\ndepthCapture = off\n"
      << substitute(e->vkbasaltKeys, argv[3]);
    return f ? 0 : fail(makeError(ErrorCode::FileNotFound, std::string("'") + argv[4] + "': cannot be written"));
  }
  if (cmd == "reference" && argc == 6) {
    const std::string convention = argv[2];
    if (convention != "postfx" && convention != "vkbasalt") return usage("reference postfx|vkbasalt ...");
    if (!effect(3)) return usage(std::string("unknown effect '") + argv[3] + "'");
    auto in = loadBytes(argv[4]);
    if (!in) return fail(in.error());
    auto out = convention == "postfx" ? vkbasalt::postfxReference(argv[3], *in) : vkbasalt::vkbasaltModel(argv[3], *in);
    if (!out) return 3;
    if (auto s = support::savePng(argv[5], *out); !s) return fail(s.error());
    return 0;
  }
  if (cmd == "compare" && argc == 4) return compare(argv[2], argv[3]);
  if (cmd == "strip") return strip(argc, argv);
  return usage("bad subcommand or argument count: '" + cmd + "'");
}
