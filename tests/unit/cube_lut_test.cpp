// The .cube parser, the PNG strip reader and the lut texture layout
// (color_lut.hpp) without a GPU: every refusal with its exact line (and
// column where one is meaningful), and what a good file gives.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <string>

#include "postfx/color_lut.hpp"

using namespace postfx;

namespace {

// A valid 2^3 cube: entry (r, g, b) = (r, g, b) scaled by 0.5 (red fastest).
std::string cube2(const std::string& header = "LUT_3D_SIZE 2\n") {
  std::string s = header;
  for (int b = 0; b < 2; ++b)
    for (int g = 0; g < 2; ++g)
      for (int r = 0; r < 2; ++r)
        s += std::to_string(r * 0.5) + " " + std::to_string(g * 0.5) + " " + std::to_string(b * 0.5) + "\n";
  return s;
}

// Parses `text` expecting a refusal at line:column whose message contains `what`.
void expectError(const std::string& text, int line, int column, const std::string& what) {
  auto r = parseCubeLut("grade.cube", text);
  ASSERT_FALSE(r.ok()) << "accepted:\n" << text;
  std::cout << "  " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::ParseError);
  EXPECT_EQ(r.error().where.file, "grade.cube");
  EXPECT_EQ(r.error().where.line, line) << r.error().describe();
  EXPECT_EQ(r.error().where.column, column) << r.error().describe();
  EXPECT_NE(r.error().message.find(what), std::string::npos) << r.error().describe();
}

}  // namespace

TEST(CubeLut, ParsesAThreeDimensionalTable) {
  auto r = parseCubeLut("a.cube", "# a comment\r\nTITLE \"warm # not a comment\"\r\n\r\n" + cube2("LUT_3D_SIZE 2 # size\n"));
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ(r->dimensions, 3u);
  EXPECT_EQ(r->size, 2u);
  EXPECT_EQ(r->title, "warm # not a comment");
  ASSERT_EQ(r->rgb.size(), 24u);
  // Entry (r=1, g=0, b=1) is index 1 + 2·(0 + 2·1) = 5.
  EXPECT_EQ(r->rgb[5 * 3 + 0], 0.5);
  EXPECT_EQ(r->rgb[5 * 3 + 1], 0.0);
  EXPECT_EQ(r->rgb[5 * 3 + 2], 0.5);
  EXPECT_EQ(r->domainMin, (std::array<double, 3>{0, 0, 0}));
  EXPECT_EQ(r->domainMax, (std::array<double, 3>{1, 1, 1}));
}

TEST(CubeLut, ParsesDomainsOneDimensionalTablesAndInputRanges) {
  auto d = parseCubeLut("a.cube", cube2("DOMAIN_MIN -0.5 0 0.25\nDOMAIN_MAX 2 1e0 +1\nLUT_3D_SIZE 2\n"));
  ASSERT_TRUE(d.ok()) << d.error().describe();
  EXPECT_EQ(d->domainMin, (std::array<double, 3>{-0.5, 0, 0.25}));
  EXPECT_EQ(d->domainMax, (std::array<double, 3>{2, 1, 1}));
  auto one = parseCubeLut("a.cube", "\xEF\xBB\xBFLUT_1D_SIZE 3\nLUT_1D_INPUT_RANGE 0 2\n0 0 0\n0.5 0.25 1\n1 1 1");
  ASSERT_TRUE(one.ok()) << one.error().describe();
  EXPECT_EQ(one->dimensions, 1u);
  EXPECT_EQ(one->size, 3u);
  EXPECT_EQ(one->domainMax, (std::array<double, 3>{2, 2, 2}));
  EXPECT_EQ(one->rgb[4], 0.25);
}

TEST(CubeLut, RefusesEachMalformedFileAtItsLine) {
  std::cout << "the refusals:\n";
  // Wrong entry count: one too few (at the last data line), one too many (at the first extra).
  std::string few = cube2();
  few.erase(few.rfind('\n', few.size() - 2) + 1);  // drop the last entry: lines 2..8 remain
  expectError(few, 8, 0, "7 entries, LUT_3D_SIZE 2 needs 8");
  expectError(cube2() + "1 1 1\n", 10, 1, "more than the 8 entries LUT_3D_SIZE 2 holds");
  // A non-numeric token, at its column.
  expectError("LUT_3D_SIZE 2\n0 0 0\n0.5 0 0\n0 0.5 0\n0.5 0.5 0\n0 0 0.5\n0.5 0 0.5\n0 0.5 0.5\n0.5 abc 0.5\n", 9, 5,
              "'abc' is not a number");
  // Size out of range, or not an integer.
  expectError("LUT_3D_SIZE 65\n", 1, 13, "LUT_3D_SIZE 65 is outside [2, 64]");
  expectError("# x\nLUT_3D_SIZE 1\n", 2, 13, "outside [2, 64]");
  expectError("LUT_1D_SIZE 65537\n", 1, 13, "LUT_1D_SIZE 65537 is outside [2, 65536]");
  expectError("LUT_3D_SIZE 17.0\n", 1, 13, "takes an integer, not '17.0'");
  expectError("LUT_3D_SIZE\n", 1, 12, "takes 1 value, 0 given");
  // NaN and infinities, in the data and in a domain.
  expectError("LUT_1D_SIZE 2\n0 0 0\n1 nan 1\n", 3, 3, "'nan' is not a finite number");
  expectError("LUT_1D_SIZE 2\n0 0 0\ninf 1 1\n", 3, 1, "'inf' is not a finite number");
  expectError("LUT_1D_SIZE 2\n0 0 0\n1 1 1e999\n", 3, 5, "'1e999' is not a finite number");
  expectError("LUT_1D_SIZE 2\nDOMAIN_MAX 1 -inf 1\n", 2, 14, "not a finite number");
  expectError("LUT_1D_SIZE 2\n0 0 0\n1 -1e39 1\n", 3, 3, "'-1e39' is outside the fp32 range");
  // Missing size: data first, or no size at all.
  expectError("TITLE \"t\"\n0 0 0\n", 2, 1, "table data before LUT_3D_SIZE or LUT_1D_SIZE");
  expectError("# only a comment\n\n", 2, 0, "no LUT_3D_SIZE or LUT_1D_SIZE");
  expectError("", 1, 0, "no LUT_3D_SIZE or LUT_1D_SIZE");
  // Both sizes.
  expectError("LUT_3D_SIZE 2\nLUT_1D_SIZE 2\n", 2, 1, "both LUT_1D_SIZE and LUT_3D_SIZE (the other on line 1)");
  // Domain min >= max, at the component of the keyword given last.
  expectError(cube2("DOMAIN_MIN 0 0 0\nDOMAIN_MAX 1 0 1\nLUT_3D_SIZE 2\n"), 2, 14, "on green");
  expectError(cube2("DOMAIN_MAX 1 1 1\nDOMAIN_MIN 0 0 1\nLUT_3D_SIZE 2\n"), 2, 16, "on blue");
  expectError("LUT_1D_SIZE 2\nLUT_1D_INPUT_RANGE 1 1\n", 2, 22, "domain min >= max on red (min 1, max 1;");
  expectError("LUT_1D_SIZE 2\nDOMAIN_MAX 1 1e-300 1\n", 2, 14, "on green (min 0, max 1e-300;");
  // A data line without exactly three values, keywords out of place, unknown or repeated.
  expectError("LUT_1D_SIZE 2\n0 0 0\n1 1\n", 3, 4, "a table entry is 3 numbers (r g b), this line has 2");
  expectError("LUT_1D_SIZE 2\n0 0 0 0\n1 1 1\n", 2, 7, "this line has 4");
  expectError("LUT_1D_SIZE 2\n0 0 0\nTITLE \"late\"\n1 1 1\n", 3, 1, "after the table data");
  expectError("LUT_3D_SIZE 2\nLUT_3D_SIZE 2\n", 2, 1, "given twice (first on line 1)");
  expectError("  GAMMA 2.2\n", 1, 3, "unknown keyword 'GAMMA'");
  expectError("TITLE no quotes\n", 1, 16, "TITLE takes a quoted string");
  expectError("DOMAIN_MIN 0 0\n", 1, 15, "takes 3 values, 2 given");
}

TEST(StripLut, ReadsTheVkBasaltLayout) {
  // 4 x 2: two tiles of 2 x 2. Pixel (x, y) = entry (r = x mod 2, g = y, b = x div 2).
  const uint32_t n = 2, w = n * n, h = n;
  std::vector<double> rgba(size_t(w) * h * 4);
  for (uint32_t y = 0; y < h; ++y)
    for (uint32_t x = 0; x < w; ++x) {
      double* p = &rgba[(size_t(y) * w + x) * 4];
      p[0] = 0.1 * (x % n), p[1] = 0.2 * y, p[2] = 0.3 * (x / n), p[3] = 1;
    }
  auto lut = lutFromStrip("s.png", w, h, rgba);
  ASSERT_TRUE(lut.ok()) << lut.error().describe();
  for (uint32_t b = 0; b < n; ++b)
    for (uint32_t g = 0; g < n; ++g)
      for (uint32_t r = 0; r < n; ++r) {
        const double* e = &lut->rgb[(r + n * (g + n * b)) * 3];
        EXPECT_EQ(e[0], 0.1 * r);
        EXPECT_EQ(e[1], 0.2 * g);
        EXPECT_EQ(e[2], 0.3 * b);
      }
  auto wrong = lutFromStrip("s.png", 6, 2, std::vector<double>(48));
  ASSERT_FALSE(wrong.ok());
  EXPECT_NE(wrong.error().describe().find("s.png"), std::string::npos);
  EXPECT_NE(wrong.error().message.find("this image is 6x2"), std::string::npos) << wrong.error().describe();
  auto notPng = decodePngStrip("s.png", std::vector<uint8_t>{'G', 'I', 'F', '8', '9', 'a', 0, 0, 0});
  ASSERT_FALSE(notPng.ok());
  EXPECT_NE(notPng.error().message.find("not a PNG"), std::string::npos);
}

TEST(LutFile, RefusesMissingFilesAndOtherExtensionsNamingThePath) {
  auto missing = loadColorLut("/nonexistent/grade.cube");
  ASSERT_FALSE(missing.ok());
  EXPECT_EQ(missing.error().code, ErrorCode::FileNotFound);
  EXPECT_NE(missing.error().message.find("/nonexistent/grade.cube"), std::string::npos);
  auto ext = loadColorLut("grade.3dl");
  ASSERT_FALSE(ext.ok());
  EXPECT_EQ(ext.error().code, ErrorCode::WrongExtension);
  auto identity = loadColorLut("");
  ASSERT_TRUE(identity.ok());
  EXPECT_EQ(identity->size, 2u);
  // A file on disk gets its path and line in the error.
  const auto path = std::filesystem::temp_directory_path() / "postfx_cube_lut_test_bad.CUBE";
  std::ofstream(path) << "LUT_3D_SIZE 2\n0 0 0\n";
  auto bad = loadColorLut(path.string());
  ASSERT_FALSE(bad.ok());
  EXPECT_EQ(bad.error().where.file, path.string());
  EXPECT_EQ(bad.error().where.line, 2);
  std::filesystem::remove(path);
}

TEST(LutTexture, HeaderAndEntryPositions) {
  ColorLut lut = identityLut();
  lut.domainMin = {-1, 0, 0};
  lut.domainMax = {1, 2, 1};
  const LutTexture t = lutTexture(lut);
  EXPECT_EQ(t.width, 4u);
  EXPECT_EQ(t.height, 3u);
  EXPECT_EQ(t.rgba[0], 2.0f);   // size
  EXPECT_EQ(t.rgba[1], 3.0f);   // dimensions
  EXPECT_EQ(t.rgba[4], 0.5f);   // red scale 1 / (1 - -1)
  EXPECT_EQ(t.rgba[8], 0.5f);   // red offset 1 / 2
  EXPECT_EQ(t.rgba[5], 0.5f);   // green scale 1 / 2
  // Entry (r=1, g=0, b=1) at texel (1 + 2·1, 1 + 0) = (3, 1): colour (1, 0, 1).
  const float* e = &t.rgba[(1 * 4 + 3) * 4];
  EXPECT_EQ(e[0], 1.0f);
  EXPECT_EQ(e[1], 0.0f);
  EXPECT_EQ(e[2], 1.0f);
  ColorLut one;
  one.dimensions = 1;
  one.size = 5000;
  one.rgb.assign(5000 * 3, 0.25);
  const LutTexture t1 = lutTexture(one);
  EXPECT_EQ(t1.width, 4096u);
  EXPECT_EQ(t1.height, 3u);  // header + two rows
  EXPECT_EQ(t1.rgba[(2 * 4096 + 903) * 4], 0.25f);  // entry 4999
}
