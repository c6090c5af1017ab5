// The postfx command-line tool, run as a user would: images in and out, the
// CPU reference as the oracle, one-line errors and non-zero exits.
#include <gtest/gtest.h>

#include <algorithm>
#include <array>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <memory>
#include <random>

#include "postfx/color.hpp"
#include "postfx/support/image_io.hpp"
#include "postfx/support/test_images.hpp"
#include "reference/reference_effects.hpp"
#include "support/bad_input_rows.hpp"
#include "support/compare.hpp"
#include "support/tolerances.hpp"

namespace postfx::testing {
namespace {

namespace fs = std::filesystem;

struct CliRun {
  int exitCode = -1;
  std::string output;  // stdout and stderr together
};

// `env`: "NAME=value " assignments for the process, or empty.
CliRun run(const std::string& args, const std::string& env = "") {
  CliRun r;
  const std::string command = env + std::string(POSTFX_CLI) + " " + args + " 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(command.c_str(), "r"), pclose);
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), int(buffer.size()), pipe.get())) r.output += buffer.data();
  const int status = pclose(pipe.release());
  r.exitCode = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  return r;
}

class CliTest : public ::testing::Test {
 protected:
  void SetUp() override {
    dir_ = fs::path(POSTFX_CLI_WORK_DIR) / ::testing::UnitTest::GetInstance()->current_test_info()->name();
    fs::create_directories(dir_);
    input_ = (dir_ / "in.png").string();
    source_ = encode(support::photoLike(160, 90), Format::RGBA8_SRGB);
    ASSERT_TRUE(support::savePng(input_, source_).ok());
  }
  fs::path dir_;
  std::string input_;
  Image source_;
};

// The CLI reads PNGs as sRGB, so shaders see linear light; the reference
// starts from the exact decode of the file's codes.
void expectMatches(const std::string& path, const PixelsD& reference) {
  auto out = support::loadImage(path);
  ASSERT_TRUE(out.ok()) << out.error().describe();
  const Difference d = compare(*out, encode(reference, Format::RGBA8_SRGB));
  std::cout << "  " << fs::path(path).filename().string() << " vs reference: " << describe(d) << "\n";
  EXPECT_LE(d.maxLsb, tolerance::kRgba8Lsb) << fs::path(path).filename().string() << ": " << describe(d);
}

TEST_F(CliTest, AppliesSepiaAndMonochromeOnBothBackendsWithinOneLsb) {
  const PixelsD in = decode(source_);
  for (const std::string backend : {"vulkan", "gl"}) {
    const std::string sepia = (dir_ / ("sepia_" + backend + ".png")).string();
    CliRun r = run("apply --backend " + backend + " --effect sepia:method=yiq " + input_ + " " + sepia);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    expectMatches(sepia, reference::sepia(in, {}));

    const std::string lut = (dir_ / ("lut_" + backend + ".png")).string();
    r = run("apply --backend " + backend + " --effect sepia:method=lut " + input_ + " " + lut);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    reference::SepiaParams lp;
    lp.method = "lut";
    expectMatches(lut, reference::sepia(in, lp));

    const std::string mono = (dir_ / ("mono_" + backend + ".png")).string();
    r = run("apply --backend " + backend + " --effect monochrome:weights=rec601 " + input_ + " " + mono);
    ASSERT_EQ(r.exitCode, 0) << r.output;
    reference::MonochromeParams mp;
    mp.weights = "rec601";
    expectMatches(mono, reference::monochrome(in, mp));
  }
  // Same bytes from both backends.
  for (const std::string name : {"sepia", "lut", "mono"}) {
    auto a = support::loadImage((dir_ / (name + "_vulkan.png")).string());
    auto b = support::loadImage((dir_ / (name + "_gl.png")).string());
    ASSERT_TRUE(a.ok() && b.ok());
    EXPECT_EQ(a->bytes, b->bytes) << name;
  }
}

// lut with a .cube given relative to the current directory: a table that
// swaps red and blue (linear, so both interpolations are exact) gives the
// input with red and blue swapped; a malformed table is one line with its
// file and line, exit 1, and no output file.
TEST_F(CliTest, AppliesALutFileNamedRelativeToTheCurrentDirectory) {
  std::ofstream(dir_ / "swap.cube") << "TITLE \"swap red and blue\"\nLUT_3D_SIZE 2\n"
                                    << "0 0 0\n0 0 1\n0 1 0\n0 1 1\n1 0 0\n1 0 1\n1 1 0\n1 1 1\n";
  std::ofstream(dir_ / "bad.cube") << "LUT_3D_SIZE 2\n0 0 0\n1 0 0\n0 1 0\n1 1 0\n0 0 1\n1 0 1\n0 1 1\n";
  PixelsD swapped = decode(source_);
  for (size_t i = 0; i < swapped.rgba.size(); i += 4) std::swap(swapped.rgba[i], swapped.rgba[i + 2]);
  const std::string cd = "cd '" + dir_.string() + "' && ";
  for (const std::string backend : {"vulkan", "gl"})
    for (const std::string mode : {"trilinear", "tetrahedral"}) {
      const std::string out = "lut_" + backend + "_" + mode + ".png";
      CliRun r = run("apply --backend " + backend + " --effect lut:file=swap.cube:interpolation=" + mode + " in.png " + out, cd);
      ASSERT_EQ(r.exitCode, 0) << r.output;
      expectMatches((dir_ / out).string(), swapped);
    }
  CliRun r = run("apply --effect lut:file=bad.cube in.png bad_out.png", cd);
  EXPECT_EQ(r.exitCode, 1) << r.output;
  EXPECT_NE(r.output.find("bad.cube:8: error[ParseError]: 7 entries, LUT_3D_SIZE 2 needs 8"), std::string::npos) << r.output;
  EXPECT_EQ(std::count(r.output.begin(), r.output.end(), '\n'), 1) << r.output;
  EXPECT_FALSE(fs::exists(dir_ / "bad_out.png"));
  std::cout << "  malformed table: " << r.output;
}

// Both orders of sepia and monochrome, each against the reference of that
// order (fused: no intermediate to round). The two references differ by far
// more than the bound (monochrome last is grey, sepia last is tinted), so an
// output in the other order fails.
TEST_F(CliTest, ChainsInTheOrderGiven) {
  const PixelsD in = decode(source_);
  const PixelsD sepiaThenMono = reference::monochrome(reference::sepia(in, {}), {});
  const PixelsD monoThenSepia = reference::sepia(reference::monochrome(in, {}), {});
  const Difference apart = compare(encode(sepiaThenMono, Format::RGBA8_SRGB), encode(monoThenSepia, Format::RGBA8_SRGB));
  std::cout << "  the two orders' references differ by " << apart.maxLsb << " LSB\n";
  ASSERT_GT(apart.maxLsb, 4 * tolerance::kRgba8Lsb) << "the test must tell the orders apart";

  const std::string a = (dir_ / "sepia_then_mono.png").string();
  CliRun r = run("apply --effect sepia --effect monochrome " + input_ + " " + a);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectMatches(a, sepiaThenMono);

  const std::string b = (dir_ / "mono_then_sepia.png").string();
  r = run("apply --effect monochrome --effect sepia " + input_ + " " + b);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  expectMatches(b, monoThenSepia);
}

// A Radiance file (values up to 4) through monochrome: the written PNG is the
// reference of monochrome on the image as the tool reads it (the RGBE-decoded
// floats), encoded as the tool writes float results (sRGB, clamped to 1).
TEST_F(CliTest, ReadsRadianceHdr) {
  const std::string hdr = (dir_ / "in.hdr").string();
  // Written by the test through stb's writer: a float image above 1.0.
  const Image src = encode(support::hdrRamp(64, 16, 4.0), Format::RGBA32F);
  ASSERT_TRUE(std::filesystem::exists(dir_));
  ASSERT_TRUE(support::saveHdr(hdr, src).ok());
  auto read = support::loadImage(hdr);
  ASSERT_TRUE(read.ok()) << read.error().describe();
  ASSERT_TRUE(isFloat(read->format)) << "a .hdr is read as floats";
  const PixelsD asRead = decode(*read);
  size_t above1 = 0;
  for (size_t i = 0; i < asRead.rgba.size(); i += 4) above1 += asRead.rgba[i] > 1.0;
  ASSERT_GT(above1, 0u) << "the input is HDR";

  const std::string out = (dir_ / "hdr.png").string();
  CliRun r = run("apply --effect monochrome " + hdr + " " + out);
  ASSERT_EQ(r.exitCode, 0) << r.output;
  const PixelsD ref = reference::monochrome(asRead, {});
  expectMatches(out, ref);
  // Not a degenerate comparison: most pixels are neither black nor clipped.
  auto written = support::loadImage(out);
  ASSERT_TRUE(written.ok());
  size_t midtones = 0;
  for (size_t i = 0; i < written->bytes.size(); i += 4) midtones += written->bytes[i] > 0 && written->bytes[i] < 255;
  EXPECT_GT(midtones, written->pixelCount() / 8) << "the ramp's grey values lie inside (0, 255)";
}

TEST(CliErrors, ListShowsEffectsAndParameters) {
  CliRun r = run("list");
  EXPECT_EQ(r.exitCode, 0);
  EXPECT_NE(r.output.find("sepia"), std::string::npos);
  EXPECT_NE(r.output.find("method : enum = yiq"), std::string::npos);
  EXPECT_NE(r.output.find("monochrome"), std::string::npos);
}

void expectOneLineError(const CliRun& r, int code, const std::string& needle) {
  EXPECT_EQ(r.exitCode, code) << r.output;
  const std::string first = r.output.substr(0, r.output.find('\n'));
  std::cout << "  " << first << "\n";
  EXPECT_EQ(first.rfind("postfx: ", 0), 0u) << r.output;
  EXPECT_NE(first.find(needle), std::string::npos) << r.output;
}

TEST(CliErrors, BadArgumentsGetOneLineAndExit2) {
  expectOneLineError(run(""), 2, "missing command");
  expectOneLineError(run("plan --size 10y10"), 2, "WIDTHxHEIGHT");
  expectOneLineError(run("render"), 2, "unknown command");
  expectOneLineError(run("apply --backend d3d9 a.png b.png"), 2, "d3d9");
  expectOneLineError(run("apply --effect sepia a.png"), 2, "IN and OUT");
  expectOneLineError(run("apply --effect sepia:method a.png b.png"), 2, "key=value");
  expectOneLineError(run("apply --colour a.png b.png"), 2, "--colour");
}

TEST(CliErrors, BadFilesAndEffectsGetOneLineAndExit1) {
  const std::string dir = POSTFX_CLI_WORK_DIR;
  fs::create_directories(dir);
  const std::string png = dir + "/errors_in.png";
  ASSERT_TRUE(support::savePng(png, encode(support::gradient(8, 8), Format::RGBA8_SRGB)).ok());
  expectOneLineError(run("apply --effect sepia " + dir + "/absent.png " + dir + "/o.png"), 1, "does not exist");
  expectOneLineError(run("apply --effect sepia " + dir + "/in.bmp " + dir + "/o.png"), 1, "WrongExtension");
  expectOneLineError(run("apply --effect sepiaa " + png + " " + dir + "/o.png"), 1, "UnknownEffect");
  expectOneLineError(run("apply --effect sepia:i=9 " + png + " " + dir + "/o.png"), 1, "OutOfRange");
  expectOneLineError(run("apply --effect sepia:gamma=1 " + png + " " + dir + "/o.png"), 1, "gamma");
  expectOneLineError(run("apply --effect sepia:i=warm " + png + " " + dir + "/o.png"), 1, "WrongType");
  expectOneLineError(run("apply --effect sepia " + png + " " + dir + "/o.jpg"), 1, ".png");
  const std::string broken = std::string(POSTFX_TEST_EFFECTS_DIR) + "/broken.pfx";
  expectOneLineError(run("apply --effect " + broken + " " + png + " " + dir + "/o.png"), 1, "broken.hlsl:7:24");
}

// `plan` opens no GPU context: with the Vulkan loader pointed at a driver
// that does not exist and Mesa's OSMesa given a gallium driver that does not
// exist, apply fails on both backends while plan prints the same plan as
// with every GPU available.
TEST(CliPlan, NeedsNoGpuContext) {
  const std::string noGpu = "VK_ICD_FILENAMES=/nonexistent/icd.json GALLIUM_DRIVER=nonexistent ";
  const std::string dir = std::string(POSTFX_CLI_WORK_DIR) + "/no_gpu";
  fs::create_directories(dir);
  const std::string png = dir + "/in.png";
  ASSERT_TRUE(support::savePng(png, encode(support::noise(8, 8), Format::RGBA8_SRGB)).ok());
  for (const std::string backend : {"vulkan", "gl"}) {
    const CliRun applied = run("apply --backend " + backend + " --effect sepia " + png + " " + dir + "/o.png", noGpu);
    std::cout << "  apply --backend " << backend << " without a GPU: exit " << applied.exitCode << ", "
              << applied.output;
    EXPECT_NE(applied.exitCode, 0) << "the backend should be unavailable here";
  }
  const std::string args = "plan --size 1920x1080 --effect gaussian_blur --effect sepia --effect monochrome";
  const CliRun withGpu = run(args);
  const CliRun without = run(args + " --backend vulkan", noGpu);
  std::cout << "  plan without a GPU: exit " << without.exitCode << "\n" << without.output;
  EXPECT_EQ(without.exitCode, 0);
  EXPECT_EQ(without.output, withGpu.output);
  EXPECT_NE(without.output.find("fused(sepia+monochrome)"), std::string::npos);
}

// A backend that cannot start is a device error (exit 1, one line naming the
// backend and what failed), never a crash: OSMesa given a gallium driver that
// does not exist used to die inside OSMesaCreateContextAttribs (exit 139).
TEST(CliErrors, UnavailableBackendIsAnErrorNotACrash) {
  const std::string dir = std::string(POSTFX_CLI_WORK_DIR) + "/no_driver";
  fs::create_directories(dir);
  const std::string png = dir + "/in.png";
  ASSERT_TRUE(support::savePng(png, encode(support::noise(8, 8), Format::RGBA8_SRGB)).ok());
  const std::string apply = " --effect sepia " + png + " " + dir + "/o.png";
  expectOneLineError(run("apply --backend gl" + apply, "GALLIUM_DRIVER=nonexistent "), 1,
                     "backend 'gl': OsmesaContext: GALLIUM_DRIVER='nonexistent'");
  expectOneLineError(run("apply --backend gl" + apply, "GALLIUM_DRIVER=zink "), 1, "GALLIUM_DRIVER='zink'");
  expectOneLineError(run("apply --backend vulkan" + apply, "VK_ICD_FILENAMES=/nonexistent/icd.json "), 1,
                     "backend 'vulkan': vkCreateInstance failed");
  EXPECT_FALSE(fs::exists(dir + "/o.png"));
}

// --- Bad inputs a user hands the tool: each was a silent wrong success --------
// (exit 0 with garbage, a truncated file or a destroyed input). Its rows go
// into docs/testing.md's bad-input table (tests/support/bad_input_rows.hpp).

std::vector<uint8_t> fileBytes(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return {std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
}

void writeBytes(const fs::path& p, const std::vector<uint8_t>& b) {
  std::ofstream(p, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(b.data()), std::streamsize(b.size()));
}

struct BadInput {
  std::string what;     // the case, in the table
  std::string args;     // postfx command line (shell)
  int exitCode;
  std::string needle;   // must appear in the first line
};

TEST_F(CliTest, BadInputsAreRefusedWithOneLine) {
  const std::string d = dir_.string();
  // A Radiance file as stb writes it, then damaged two ways.
  const fs::path hdr = dir_ / "good.hdr";
  ASSERT_TRUE(support::saveHdr(hdr.string(), encode(support::hdrRamp(64, 32, 4.0), Format::RGBA32F)).ok());
  std::vector<uint8_t> bytes = fileBytes(hdr);
  const size_t header = std::string(bytes.begin(), bytes.begin() + 200).find("+X 64\n") + 6;
  std::vector<uint8_t> random = bytes;
  std::mt19937 rng(7);
  for (size_t i = header; i < random.size(); ++i) random[i] = uint8_t(rng());
  writeBytes(dir_ / "random.hdr", random);
  writeBytes(dir_ / "truncated.hdr", std::vector<uint8_t>(bytes.begin(), bytes.begin() + long(header + (bytes.size() - header) * 3 / 4)));
  // A JPEG named .png (the JPEG signature, then an APP0 segment).
  writeBytes(dir_ / "photo.png", {0xFF, 0xD8, 0xFF, 0xE0, 0x00, 0x10, 'J', 'F', 'I', 'F', 0, 1, 1, 0, 0, 1, 0, 1, 0, 0});
  fs::remove(dir_ / "o.png");  // the work folder outlives runs
  fs::remove(dir_ / "link_to_in.png");
  fs::create_symlink(input_, dir_ / "link_to_in.png");
  fs::remove(dir_ / "full.png");
  fs::create_symlink("/dev/full", dir_ / "full.png");

  const std::vector<BadInput> cases = {
      {"OUT is IN", "apply --effect sepia " + input_ + " " + input_, 2, "is the input file"},
      {"OUT is IN, spelled differently", "apply --effect sepia " + input_ + " " + d + "/../" + dir_.filename().string() + "/./in.png", 2, "is the input file"},
      {"OUT is a symlink to IN", "apply --effect sepia " + input_ + " " + d + "/link_to_in.png", 2, "is the input file"},
      {"parameter given twice", "apply --effect sepia:method=yiq:method=lut " + input_ + " " + d + "/o.png", 2, "'method' is given twice"},
      {"Canny with low_threshold > high_threshold", "apply --effect canny:low_threshold=0.6:high_threshold=0.3 " + input_ + " " + d + "/o.png", 1,
       "low_threshold (0.6) must not exceed high_threshold (0.3)"},
      {"--format bogus", "apply --format bogus " + input_ + " " + d + "/o.png", 2, "--format 'bogus'"},
      {"--input-format bogus", "plan --input-format bogus", 2, "--input-format 'bogus'"},
      {".hdr with a valid header and random data", "apply --effect monochrome " + d + "/random.hdr " + d + "/o.png", 1, "row 0 (byte"},
      {"truncated .hdr", "apply --effect monochrome " + d + "/truncated.hdr " + d + "/o.png", 1, "(truncated)"},
      {"JPEG named .png", "apply --effect sepia " + d + "/photo.png " + d + "/o.png", 1, "the content is a JPEG"},
      {"OUT on a full disk (/dev/full)", "apply --effect sepia " + input_ + " " + d + "/full.png", 1, "No space left on device"},
  };
  std::vector<BadInputRow> rows;
  for (const BadInput& c : cases) {
    SCOPED_TRACE(c.what);
    const std::vector<uint8_t> before = fileBytes(input_);
    const CliRun r = run(c.args);
    expectOneLineError(r, c.exitCode, c.needle);
    EXPECT_EQ(fileBytes(input_), before) << "the input was changed";
    std::string first = r.output.substr(0, r.output.find('\n'));
    for (const std::string& path : {d + "/../" + dir_.filename().string(), d})  // shorter paths in the table
      for (size_t at; (at = first.find(path)) != std::string::npos;) first.replace(at, path.size(), "DIR");
    std::cout << "  " << c.what << ": exit " << r.exitCode << ": " << first << "\n";
    rows.push_back({"CLI", c.what, "exit " + std::to_string(c.exitCode), first});
  }
  EXPECT_FALSE(fs::exists(dir_ / "o.png")) << "a refused run wrote an output";
  EXPECT_TRUE(fs::is_character_file("/dev/full"));
  EXPECT_TRUE(writeBadInputRows("cli", rows));
}

// A write that fails half-way (here: the file-size limit, with SIGXFSZ
// ignored so write() returns EFBIG) leaves the previous OUT as it was and no
// temporary file behind.
TEST_F(CliTest, FailedWriteLeavesThePreviousOutputIntact) {
  const fs::path out = dir_ / "kept.png";
  const std::vector<uint8_t> previous = {'p', 'r', 'e', 'v'};
  writeBytes(out, previous);
  // popen runs /bin/sh: limit only the postfx process (1 KiB blocks: 4 KiB, the PNG is larger).
  const std::string cmd = "(trap '' XFSZ; ulimit -f 4; " + std::string(POSTFX_CLI) + " apply --effect sepia " + input_ +
                          " " + out.string() + ") 2>&1";
  std::unique_ptr<FILE, int (*)(FILE*)> pipe(popen(cmd.c_str(), "r"), pclose);
  std::string text;
  std::array<char, 512> buffer{};
  while (fgets(buffer.data(), int(buffer.size()), pipe.get())) text += buffer.data();
  const int status = pclose(pipe.release());
  std::cout << "  " << text;
  ASSERT_TRUE(WIFEXITED(status));
  EXPECT_EQ(WEXITSTATUS(status), 1) << text;
  EXPECT_NE(text.find("File too large"), std::string::npos) << text;
  EXPECT_EQ(fileBytes(out), previous) << "the previous output was replaced by a partial one";
  for (const auto& e : fs::directory_iterator(dir_))
    EXPECT_EQ(e.path().filename().string().find(".tmp-"), std::string::npos) << "temporary left: " << e.path();
}

// A 16-bit PNG keeps its precision through the chain: grey code 0x40FF is
// 64.74/255; read at 8 bits (v >> 8) it came out as 64, read at 16 bits and
// carried as RGBA32F through monochrome (weights sum to 1: grey stays grey)
// it is written as the nearest 8-bit code, 65.
TEST_F(CliTest, SixteenBitPngKeepsItsPrecisionThroughTheChain) {
  const uint16_t code = 0x40FF;
  PixelsD px{8, 8, std::vector<double>(256)};
  for (size_t i = 0; i < px.rgba.size(); ++i) px.rgba[i] = i % 4 == 3 ? 1.0 : srgbToLinear(code / 65535.0);
  const fs::path in = dir_ / "deep.png", out = dir_ / "deep_out.png";
  ASSERT_TRUE(support::savePng16(in.string(), encode(px, Format::RGBA32F)).ok());
  const CliRun r = run("apply --effect monochrome " + in.string() + " " + out.string());
  ASSERT_EQ(r.exitCode, 0) << r.output;
  auto img = support::loadImage(out.string());
  ASSERT_TRUE(img.ok()) << img.error().describe();
  std::cout << "  16-bit 0x40FF grey → output code " << int(img->bytes[0]) << " (8-bit truncation gave 64)\n";
  EXPECT_EQ(img->bytes[0], 65);
  EXPECT_EQ(img->bytes[1], 65);
}

}  // namespace
}  // namespace postfx::testing
