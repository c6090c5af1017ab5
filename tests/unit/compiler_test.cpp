// The compiler path without a GPU: errors located at file:line:col, the lint
// rejecting what a backend cannot run, reflection of the cbuffer.
#include <gtest/gtest.h>

#include <algorithm>
#include <iostream>

#include "postfx/compiler.hpp"

using namespace postfx;

namespace {

ShaderSource fragment(std::string text, std::string path = "test.hlsl") {
  return {std::move(path), std::move(text), ShaderLanguage::Hlsl, ShaderStage::Fragment, "main"};
}

const char* kGood = R"(
cbuffer Params : register(b0) { float3 tint; float gain; int mode; };
Texture2D source : register(t0);
Texture2D lut : register(t1);
SamplerState smp : register(s0);
float4 main(float4 p : SV_Position, float2 uv : TEXCOORD0) : SV_Target {
  return source.Sample(smp, uv) * gain + lut.Sample(smp, uv) * float4(tint, mode);
})";

}  // namespace

TEST(Compiler, CompilesHlslAndReflectsTheCbuffer) {
  auto r = compileShader(fragment(kGood));
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_FALSE(r->spirv.empty());
  const auto& refl = r->reflection;
  ASSERT_EQ(refl.uniforms.size(), 3u);
  EXPECT_EQ(refl.uniforms[0].name, "tint");
  EXPECT_EQ(refl.uniforms[0].offset, 0u);
  EXPECT_EQ(refl.uniforms[0].type, UniformType::Float3);
  EXPECT_EQ(refl.uniforms[1].name, "gain");
  EXPECT_EQ(refl.uniforms[1].offset, 12u) << "HLSL packing: a float fills the float3's register";
  EXPECT_EQ(refl.uniforms[2].offset, 16u);
  EXPECT_EQ(refl.uniforms[2].type, UniformType::Int);
  EXPECT_EQ(refl.textureSlots, 2u);
}

TEST(Compiler, ErrorCarriesFileLineAndColumn) {
  auto r = compileShader(fragment("float4 main(float2 uv : TEXCOORD0) : SV_Target {\n"
                                  "  float x = 1.0;\n"
                                  "  return float4(x, missing_name, 0, 1);\n"
                                  "}\n",
                                  "shaders/bad.hlsl"));
  ASSERT_FALSE(r.ok());
  const Error& e = r.error();
  std::cout << "  error seen: " << e.describe() << "\n";
  EXPECT_EQ(e.code, ErrorCode::CompileError);
  EXPECT_EQ(e.where.file, "shaders/bad.hlsl");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_EQ(e.where.column, 20);
  EXPECT_NE(e.message.find("missing_name"), std::string::npos);
}

TEST(Compiler, MissingEntryPointIsACompileError) {
  auto s = fragment(kGood);
  s.entry = "PSMain";
  auto r = compileShader(s);
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::CompileError);
}

TEST(Compiler, LintRejectsPushConstants) {
  ShaderSource s{"pc.glsl", R"(#version 450
layout(push_constant) uniform P { float gain; } pc;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() { color = vec4(pc.gain, uv, 1); })", ShaderLanguage::Glsl, ShaderStage::Fragment, "main"};
  auto r = compileShader(s);
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::LintError);
  EXPECT_NE(r.error().message.find("push constants"), std::string::npos);
}

TEST(Compiler, HlslGlobalsLandInTheBindingZeroCbuffer) {
  auto r = compileShader(fragment(R"(
float gain;
float4 main(float2 uv : TEXCOORD0) : SV_Target { return float4(gain, uv, 1); })"));
  ASSERT_TRUE(r.ok()) << r.error().describe();
  ASSERT_EQ(r->reflection.uniforms.size(), 1u);
  EXPECT_EQ(r->reflection.uniforms[0].name, "gain");
}

TEST(Compiler, LintRejectsCbufferOffTheConvention) {
  auto r = compileShader(fragment(R"(
cbuffer Params : register(b1) { float gain; };
float4 main(float2 uv : TEXCOORD0) : SV_Target { return float4(gain, 0, 0, 1); })"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::BindingError);
  std::cout << "  error seen: " << r.error().describe() << "\n";
}

TEST(Compiler, LintRejectsCbufferLayoutsGlslCannotExpress) {
  auto r = compileShader(fragment(R"(
cbuffer Params : register(b0) { float gain; float3 tint; };
float4 main(float2 uv : TEXCOORD0) : SV_Target { return float4(tint * gain, 1); })"));
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::BindingError);
  EXPECT_NE(r.error().message.find("'tint'"), std::string::npos);
}

TEST(Compiler, LintRejectsTextureRegistersPastTheLimit) {
  auto r = compileShader(fragment(R"(
Texture2D source : register(t16);
SamplerState smp : register(s0);
float4 main(float2 uv : TEXCOORD0) : SV_Target { return source.Sample(smp, uv); })"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::BindingError);
}

TEST(Compiler, LintRejectsInputsTheVertexShaderDoesNotProvide) {
  auto r = compileShader(fragment(R"(
float4 main(float2 uv : TEXCOORD0, float3 n : NORMAL) : SV_Target { return float4(uv, n.x, 1); })"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::LintError);
  std::cout << "  error seen: " << r.error().describe() << "\n";
}

TEST(Compiler, LintRejectsMultipleRenderTargets) {
  auto r = compileShader(fragment(R"(
struct O { float4 a : SV_Target0; float4 b : SV_Target1; };
O main(float2 uv : TEXCOORD0) { O o; o.a = 1; o.b = 0; return o; })"));
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::LintError);
}

TEST(Compiler, IncludesTheBuiltinColourHeader) {
  auto r = compileShader(fragment(R"(
#include "postfx/color.hlsli"
Texture2D source : register(t0);
float4 main(float4 p : SV_Position) : SV_Target {
  float4 c = source.Load(int3(p.xy, 0));
  return float4(pfx_linear_to_srgb(c.rgb), dot(PFX_REC709, c.rgb));
})"));
  ASSERT_TRUE(r.ok()) << r.error().describe();
  ASSERT_GE(r->dependencies.size(), 2u);
  EXPECT_EQ(r->dependencies[1], "<built-in>/postfx/color.hlsli");
}

TEST(Compiler, MissingIncludeIsLocated) {
  auto r = compileShader(fragment("#include \"nowhere.hlsli\"\nfloat4 main() : SV_Target { return 0; }\n", "inc.hlsl"));
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().where.line, 1);
}

TEST(Compiler, AcceptsVulkanGlsl) {
  ShaderSource s{"probe.glsl", R"(#version 450
layout(binding = 1) uniform sampler2D source;
layout(location = 0) in vec2 uv;
layout(location = 0) out vec4 color;
void main() { color = texture(source, uv); })", ShaderLanguage::Glsl, ShaderStage::Fragment, "main"};
  auto r = compileShader(s);
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ(r->reflection.textureSlots, 1u);
}

// spirv-opt fully unrolls any [unroll] loop it can count: 100,000 iterations
// took minutes (the CLI timed out at 120 s). A shader whose loops would
// unroll past 1024 iterations in all, nesting multiplied, is refused at the
// [unroll] line that passes it.
TEST(Compiler, UnrollPastTheBoundIsRefusedAtItsLine) {
  auto shader = [](const std::string& prologue, const std::string& loops) {
    return "Texture2D source : register(t0);\n" + prologue +
           "float4 main(float4 p : SV_Position) : SV_Target {\n"
           "  float4 c = source.Load(int3(p.xy, 0));\n" + loops + "  return c;\n}\n";
  };
  const std::string body = " c = c * 0.999 + 0.001;\n";
  struct Case {
    const char* what;
    std::string prologue, loops;
    bool refused;
  };
  const std::vector<Case> cases = {
      {"literal bound", "", "  [unroll] for (int i = 0; i < 100000; ++i)" + body, true},
      {"uint, <=", "", "  [unroll] for (uint i = 0u; i <= 1024u; ++i)" + body, true},  // 1025
      {"counting down", "", "  [unroll] for (int i = 9000; i > 0; --i)" + body, true},
      {"bound in a local", "", "  int n = 100000;\n  [unroll] for (int i = 0; i < n; ++i)" + body, true},
      {"static const", "static const int N = 100000;\n", "  [unroll] for (int i = 0; i < N; ++i)" + body, true},
      {"macro", "#define N 100000\n", "  [unroll] for (int i = 0; i < N; ++i)" + body, true},
      {"nested 100 x 100", "",
       "  [unroll] for (int i = 0; i < 100; ++i)\n  [unroll] for (int j = 0; j < 100; ++j)" + body, true},
      {"two loops of 600 in a row", "",
       "  [unroll] for (int i = 0; i < 600; ++i)" + body + "  [unroll] for (int j = 0; j < 600; ++j)" + body, true},
      {"64", "", "  [unroll] for (int i = 0; i < 64; ++i)" + body, false},
      {"nested 8 x 16", "",
       "  [unroll] for (int i = 0; i < 8; ++i)\n  [unroll] for (int j = 0; j < 16; ++j)" + body, false},
      {"not marked", "", "  for (int i = 0; i < 100000; ++i)" + body, false},
  };
  for (const Case& c : cases) {
    const std::string text = shader(c.prologue, c.loops);
    auto r = compileShader(fragment(text, "unroll.hlsl"));
    if (!c.refused) {
      EXPECT_TRUE(r.ok()) << c.what << ": " << r.error().describe();
      continue;
    }
    ASSERT_FALSE(r.ok()) << c.what << " was accepted";
    std::cout << "  " << c.what << ": " << r.error().describe() << "\n";
    EXPECT_EQ(r.error().code, ErrorCode::CompileError);
    EXPECT_NE(r.error().message.find("at most 1024 iterations are unrolled per shader"), std::string::npos)
        << r.error().describe();
    const bool second = c.what == std::string("nested 100 x 100") || c.what == std::string("two loops of 600 in a row");
    const size_t at = text.find("[unroll]", second ? text.find("[unroll]") + 1 : 0);
    EXPECT_EQ(r.error().where.line, 1 + int(std::count(text.begin(), text.begin() + long(at), '\n'))) << c.what;
  }
}
