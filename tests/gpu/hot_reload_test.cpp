// Hot reload on every backend: an effect file edited on disk is swapped in
// when it compiles, kept as it was (with its error reported) when it does not,
// and its parameters survive the swap.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>
#include <fstream>
#include <thread>

#include "postfx/support/test_images.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

namespace fs = std::filesystem;

void write(const fs::path& p, const std::string& text) {
  std::ofstream(p, std::ios::binary) << text;
  // Make sure the stamp changes even on coarse-mtime filesystems.
  fs::last_write_time(p, fs::last_write_time(p) + std::chrono::seconds(2));
}

const char* kPfx = R"({
  "name": "tint", "per_pixel": "tint_pixel",
  "parameters": { "gain": { "type": "float", "default": 1.0, "min": 0, "max": 2 } },
  "passes": [ { "name": "main", "shader": "tint.hlsl", "inputs": ["input"] } ]
})";

std::string shader(const std::string& expression) {
  return "#ifndef PFX_FUSED\ncbuffer Params : register(b0) { float gain; };\nTexture2D source : register(t0);\n#endif\n"
         "float4 tint_pixel(float4 c) { return float4(" + expression + ", c.a); }\n"
         "#ifndef PFX_FUSED\nfloat4 main(float4 p : SV_Position) : SV_Target {\n"
         "  return tint_pixel(source.Load(int3(p.xy, 0)));\n}\n#endif\n";
}

class HotReload : public ::testing::TestWithParam<std::string> {};

TEST_P(HotReload, SwapsInWhatCompilesAndKeepsWhatDoesNot) {
  TestBackend& backend = sharedBackend(GetParam());
  DebugMessageGuard guard(backend);
  Device& device = backend.device();
  const fs::path dir = fs::path(POSTFX_GALLERY_DIR).parent_path() / ("hot_reload_" + GetParam());
  fs::remove_all(dir);
  fs::create_directories(dir);
  write(dir / "tint.pfx", kPfx);
  write(dir / "tint.hlsl", shader("c.rgb * gain"));

  Registry registry = Registry::withBuiltins();
  registry.addSearchPath(dir);
  Chain chain(device, registry);
  auto tint = chain.insert("tint", {{"gain", 0.5}});
  ASSERT_TRUE(tint.ok()) << tint.error().describe();
  ASSERT_TRUE(chain.insert("monochrome").ok());  // fused with tint: reload must rebuild the fusion

  Image in(4, 1, Format::RGBA8_UNORM);
  for (size_t i = 0; i < in.bytes.size(); ++i) in.bytes[i] = 200;
  auto tex = device.createTexture({in.width, in.height, in.format});
  ASSERT_TRUE(tex.ok() && device.upload(*tex, in.bytes).ok());
  auto run = [&]() {
    auto out = chain.apply({*tex});
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img(in.width, in.height, in.format);
    EXPECT_TRUE(device.download(*out, img.bytes).ok());
    return int(img.bytes[0]);
  };
  EXPECT_EQ(run(), 100);  // 200 * 0.5, grey stays grey through monochrome
  EXPECT_TRUE(chain.reloadChanged().reloaded.empty()) << "nothing changed";

  write(dir / "tint.hlsl", shader("c.rgb * gain * 0.5"));
  auto report = chain.reloadChanged();
  ASSERT_EQ(report.reloaded.size(), 1u);
  EXPECT_TRUE(report.errors.empty());
  EXPECT_EQ(std::get<double>(*chain.param(*tint, "gain")), 0.5) << "the parameter survives";
  EXPECT_EQ(run(), 50);

  write(dir / "tint.hlsl", shader("c.rgb * gain * undefined_name"));
  report = chain.reloadChanged();
  EXPECT_TRUE(report.reloaded.empty());
  ASSERT_EQ(report.errors.size(), 1u);
  std::cout << "  reload refused: " << report.errors[0].describe() << "\n";
  EXPECT_NE(report.errors[0].where.file.find("tint.hlsl"), std::string::npos);
  EXPECT_EQ(report.errors[0].where.line, 5);
  EXPECT_EQ(run(), 50) << "the last good version keeps running";

  ASSERT_TRUE(chain.setParam(*tint, "gain", 2.0).ok());
  EXPECT_EQ(run(), 200) << "parameters change without a reload";
  device.destroyTexture(*tex);
}

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }
INSTANTIATE_TEST_SUITE_P(Backends, HotReload, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
