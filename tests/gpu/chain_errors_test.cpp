// The chain's use cases and its errors on every backend: insert by name or
// file, apply, remove; every bad input returns its error and leaves the chain
// exactly as it was (same effects, same parameters, same output pixels).
#include <gtest/gtest.h>

#include "postfx/support/test_images.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing {
namespace {

class ChainTest : public ::testing::TestWithParam<std::string> {
 protected:
  void SetUp() override {
    backend_ = &sharedBackend(GetParam());
    guard_.emplace(*backend_);
    input_ = encode(support::photoLike(64, 48), Format::RGBA8_UNORM);
    auto tex = device().createTexture({input_.width, input_.height, input_.format});
    ASSERT_TRUE(tex.ok()) << tex.error().describe();
    texture_ = *tex;
    ASSERT_TRUE(device().upload(texture_, input_.bytes).ok());
  }
  void TearDown() override {
    device().destroyTexture(texture_);
    guard_.reset();
  }
  Device& device() { return backend_->device(); }

  Image applyAndRead(Chain& chain) {
    auto out = chain.apply({texture_, 0, 0});
    EXPECT_TRUE(out.ok()) << out.error().describe();
    Image img(input_.width, input_.height, input_.format);
    if (out) {
      EXPECT_TRUE(device().download(*out, img.bytes).ok());
    }
    return img;
  }

  struct Snapshot {
    std::vector<std::string> names;
    std::vector<std::string> params;
    std::vector<uint8_t> pixels;
    bool operator==(const Snapshot&) const = default;
  };
  Snapshot snapshot(Chain& chain) {
    Snapshot s;
    for (const auto& e : chain.effects()) {
      s.names.push_back(e.name);
      for (const auto& p : *chain.params(e.handle)) s.params.push_back(p.name + "=" + toString(*chain.param(e.handle, p.name)));
    }
    s.pixels = applyAndRead(chain).bytes;
    return s;
  }

  // Asserts the call failed with `code` and the chain is unchanged.
  template <typename F>
  void expectRefusedUnchanged(Chain& chain, ErrorCode code, F&& call) {
    const Snapshot before = snapshot(chain);
    const Error e = call();
    std::cout << "  refused: " << e.describe() << "\n";
    EXPECT_EQ(e.code, code) << e.describe();
    EXPECT_TRUE(snapshot(chain) == before) << "the chain changed after a refused call";
  }

  TestBackend* backend_ = nullptr;
  std::optional<DebugMessageGuard> guard_;
  Image input_;
  TextureHandle texture_;
};

std::string backendName(const ::testing::TestParamInfo<std::string>& info) { return info.param; }

template <typename T>
Error errorOf(const Result<T>& r) {
  EXPECT_FALSE(r.ok());
  return r.ok() ? Error{} : r.error();
}

const std::string kEffects = POSTFX_TEST_EFFECTS_DIR;

TEST_P(ChainTest, InsertApplyRemove) {
  ChainOptions unfused;  // so that removing the copy leaves the same passes
  unfused.fuse = false;
  Chain chain(device(), testRegistry(), unfused);
  auto empty = chain.apply({texture_, 0, 0});
  ASSERT_TRUE(empty.ok());
  EXPECT_EQ(*empty, texture_) << "an empty chain returns its input";
  auto sepia = chain.insert("sepia");
  ASSERT_TRUE(sepia.ok()) << sepia.error().describe();
  auto mono = chain.insert("monochrome", {}, Position::before(*sepia));
  ASSERT_TRUE(mono.ok()) << mono.error().describe();
  auto copy = chain.insert(kEffects + "/copy.pfx", {}, Position::at(1));
  ASSERT_TRUE(copy.ok()) << copy.error().describe();
  std::vector<std::string> order;
  for (const auto& e : chain.effects()) order.push_back(e.name);
  EXPECT_EQ(order, (std::vector<std::string>{"monochrome", "copy", "sepia"}));
  const Image three = applyAndRead(chain);
  ASSERT_TRUE(chain.remove(*copy).ok());
  EXPECT_EQ(chain.size(), 2u);
  EXPECT_EQ(applyAndRead(chain).bytes, three.bytes) << "removing a copy changes nothing";
  EXPECT_EQ(errorOf(chain.remove(*copy)).code, ErrorCode::InvalidHandle);
  ASSERT_TRUE(chain.setParam(*sepia, "method", std::string("lut")).ok());
  EXPECT_EQ(std::get<std::string>(*chain.param(*sepia, "method")), "lut");
}

TEST_P(ChainTest, RunsGlslEffects) {
  Chain chain(device(), testRegistry());
  auto inv = chain.insert("glsl_invert");
  ASSERT_TRUE(inv.ok()) << inv.error().describe();
  const Image out = applyAndRead(chain);
  for (size_t i = 0; i < out.bytes.size(); ++i)
    ASSERT_EQ(out.bytes[i], i % 4 == 3 ? input_.bytes[i] : 255 - input_.bytes[i]) << i;
  ASSERT_TRUE(chain.setParam(*inv, "amount", 0.0).ok());
  EXPECT_EQ(applyAndRead(chain).bytes, input_.bytes);
}

TEST_P(ChainTest, RefusesUnknownNames) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("sepia").ok());
  expectRefusedUnchanged(chain, ErrorCode::UnknownEffect, [&] { return errorOf(chain.insert("sepai")); });
}

TEST_P(ChainTest, RefusesMissingFiles) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  expectRefusedUnchanged(chain, ErrorCode::FileNotFound,
                         [&] { return errorOf(chain.insert(kEffects + "/nothing_here.pfx")); });
}

TEST_P(ChainTest, RefusesWrongExtensions) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("monochrome").ok());
  expectRefusedUnchanged(chain, ErrorCode::WrongExtension, [&] { return errorOf(chain.insert("wrong_ext")); });
  expectRefusedUnchanged(chain, ErrorCode::WrongExtension,
                         [&] { return errorOf(chain.insert(kEffects + "/copy.hlsl")); });
}

TEST_P(ChainTest, RefusesHlslThatDoesNotCompile) {
  Chain chain(device(), testRegistry());
  ASSERT_TRUE(chain.insert("sepia").ok());
  expectRefusedUnchanged(chain, ErrorCode::CompileError, [&] {
    Error e = errorOf(chain.insert("broken"));
    EXPECT_NE(e.where.file.find("broken.hlsl"), std::string::npos);
    EXPECT_EQ(e.where.line, 7);
    EXPECT_NE(e.describe().find("broken.hlsl:7:24"), std::string::npos) << e.describe();
    return e;
  });
}

TEST_P(ChainTest, RefusesBadParameters) {
  Chain chain(device(), testRegistry());
  auto sepia = chain.insert("sepia");
  ASSERT_TRUE(sepia.ok());
  expectRefusedUnchanged(chain, ErrorCode::WrongType,
                         [&] { return errorOf(chain.setParam(*sepia, "i", std::string("warm"))); });
  expectRefusedUnchanged(chain, ErrorCode::OutOfRange, [&] { return errorOf(chain.setParam(*sepia, "i", 5.0)); });
  expectRefusedUnchanged(chain, ErrorCode::OutOfRange,
                         [&] { return errorOf(chain.setParam(*sepia, "method", std::string("hsv"))); });
  expectRefusedUnchanged(chain, ErrorCode::UnknownParameter,
                         [&] { return errorOf(chain.setParam(*sepia, "gamma", 1.0)); });
  expectRefusedUnchanged(chain, ErrorCode::OutOfRange,
                         [&] { return errorOf(chain.insert("monochrome", {{"tint_light", std::array<double, 3>{2, 0, 0}}})); });
  expectRefusedUnchanged(chain, ErrorCode::WrongType,
                         [&] { return errorOf(chain.insert("monochrome", {{"weights", 1.0}})); });
  expectRefusedUnchanged(chain, ErrorCode::InvalidArgument,
                         [&] { return errorOf(chain.insert("monochrome", {}, Position::at(7))); });
}

TEST_P(ChainTest, ParameterChangesReachThePixels) {
  Chain chain(device(), testRegistry());
  auto sepia = chain.insert("sepia", {{"method", std::string("lut")}});
  ASSERT_TRUE(sepia.ok());
  const Image warm = applyAndRead(chain);
  ASSERT_TRUE(chain.setParam(*sepia, "i", -0.2).ok());
  const Image cool = applyAndRead(chain);
  EXPECT_NE(warm.bytes, cool.bytes) << "changing i regenerates the tone lookup";
  ASSERT_TRUE(chain.setParam(*sepia, "i", 0.2).ok());
  EXPECT_EQ(applyAndRead(chain).bytes, warm.bytes);
}

INSTANTIATE_TEST_SUITE_P(Backends, ChainTest, ::testing::ValuesIn(backendNames()), backendName);

}  // namespace
}  // namespace postfx::testing
