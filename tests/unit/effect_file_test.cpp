// Effect files without a GPU: schema errors at path:line:col, the name and
// extension rules of the registry, the binding check of linkEffect.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "postfx/effect.hpp"
#include "postfx/registry.hpp"

using namespace postfx;

namespace {

Error parseError(const std::string& text) {
  auto r = parseEffectDescription("fx/test.pfx", text);
  EXPECT_FALSE(r.ok()) << "accepted: " << text;
  if (r.ok()) return {};
  std::cout << "  error seen: " << r.error().describe() << "\n";
  return r.error();
}

const std::string kEffectsDir = POSTFX_TEST_EFFECTS_DIR;

}  // namespace

TEST(EffectFile, ParsesAWellFormedDescription) {
  auto r = parseEffectDescription("fx/a.pfx", R"({
    "name": "a", "description": "d",
    "parameters": {
      "z_gain": { "type": "float", "default": 0.5, "min": 0, "max": 1 },
      "mode": { "type": "enum", "choices": ["x", "y"], "default": "y" },
      "tint": { "type": "float3", "default": [1, 0.5, 0], "min": 0, "max": [1, 1, 1] }
    },
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input", {"source": "input", "filter": "linear"}] } ]
  })");
  ASSERT_TRUE(r.ok()) << r.error().describe();
  ASSERT_EQ(r->params.size(), 3u);
  EXPECT_EQ(r->params[0].name, "z_gain") << "declaration order is kept";
  EXPECT_EQ(r->params[1].defaultValue[0], 1.0);
  EXPECT_EQ(r->params[2].max[2], 1.0);
  EXPECT_EQ(r->passes[0].inputs[1].filter, Filter::Linear);
}

TEST(EffectFile, JsonSyntaxErrorIsLocated) {
  Error e = parseError("{\n  \"name\": \"a\",\n  \"passes\": [ }\n");
  EXPECT_EQ(e.code, ErrorCode::ParseError);
  EXPECT_EQ(e.where.file, "fx/test.pfx");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_EQ(e.where.column, 15);
}

TEST(EffectFile, UnknownKeyIsLocated) {
  Error e = parseError("{\n  \"name\": \"a\",\n  \"pases\": []\n}");
  EXPECT_EQ(e.where.line, 3);
  EXPECT_EQ(e.where.column, 3);
  EXPECT_NE(e.message.find("pases"), std::string::npos);
}

TEST(EffectFile, WrongTypeIsLocated) {
  Error e = parseError(R"({"name": "a", "passes": [
  {"name": "p", "shader": 5}]})");
  EXPECT_EQ(e.where.line, 2);
  EXPECT_EQ(e.where.column, 17) << "an object member is located at its key";
}

TEST(EffectFile, DefaultOutOfRangeIsRefused) {
  Error e = parseError(R"({"name": "a", "parameters": {"g": {"type": "float", "default": 2, "max": 1}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_NE(e.message.find("outside"), std::string::npos);
}

TEST(EffectFile, ShaderExtensionIsChecked) {
  Error e = parseError(R"({"name": "a", "passes": [{"name": "p", "shader": "a.fx"}]})");
  EXPECT_EQ(e.code, ErrorCode::WrongExtension);
}

TEST(EffectFile, InputsMustNameSomething) {
  Error e = parseError(R"({"name": "a", "passes": [{"name": "p", "shader": "a.hlsl", "inputs": ["later"]}]})");
  EXPECT_NE(e.message.find("later"), std::string::npos);
}

TEST(EffectFile, ReservedParameterNamesAreRefused) {
  parseError(R"({"name": "a", "parameters": {"pfx_time": {"type": "float", "default": 0}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
}

TEST(EffectFile, ConditionsMayListAlternativeValues) {
  auto r = parseEffectDescription("fx/a.pfx", R"({
    "name": "a",
    "parameters": { "levels": { "type": "enum", "choices": ["3", "4", "5"], "default": "3" },
                    "k": { "type": "float", "default": 0 } },
    "identity_when": { "k": [0, 2] },
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "skip_when": { "levels": ["3", "4"] } } ]
  })");
  ASSERT_TRUE(r.ok()) << r.error().describe();
  ASSERT_EQ(r->passes[0].skipWhen.size(), 1u);
  ASSERT_EQ(r->passes[0].skipWhen[0].anyOf.size(), 2u);
  EXPECT_EQ(r->passes[0].skipWhen[0].anyOf[1][0], 1.0) << "enum alternatives are choice indices";
  ASSERT_EQ(r->identityWhen[0].anyOf.size(), 2u);
  EXPECT_EQ(r->identityWhen[0].anyOf[1][0], 2.0);
  Error e = parseError(R"({"name": "a", "parameters": { "levels": { "type": "enum", "choices": ["3", "4"], "default": "3" } },
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input"],
    "skip_when": { "levels": ["3", "9"] } } ]})");
  EXPECT_EQ(e.where.line, 3) << "the bad alternative is located";
  EXPECT_NE(e.message.find("choices"), std::string::npos);
  parseError(R"({"name": "a", "parameters": { "k": { "type": "float", "default": 0 } },
    "identity_when": { "k": [] }, "passes": [ { "name": "p", "shader": "a.hlsl" } ]})");
}

TEST(EffectFile, RepeatedPassesAreChecked) {
  const std::string params = R"("parameters": { "n": { "type": "int", "default": 4, "min": 1, "max": 100 },
                                                 "f": { "type": "float", "default": 1 } },)";
  auto ok = parseEffectDescription("fx/a.pfx", R"({"name": "a", )" + params + R"(
    "passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "max": "n", "check_every": 2 } },
                { "name": "q", "shader": "a.hlsl", "inputs": ["p"] } ]})");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  EXPECT_TRUE(ok->passes[0].repeat.enabled);
  EXPECT_EQ(ok->passes[0].repeat.maxParam, "n");
  EXPECT_EQ(ok->passes[0].repeat.checkEvery, 2u);
  Error last = parseError(R"({"name": "a", "passes": [
    { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "max": 3 } } ]})");
  EXPECT_EQ(last.where.line, 2);
  EXPECT_NE(last.message.find("last pass"), std::string::npos);
  Error floatBound = parseError(R"({"name": "a", )" + params + R"( "passes": [
    { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "max": "f" } },
    { "name": "q", "shader": "a.hlsl", "inputs": ["p"] } ]})");
  EXPECT_NE(floatBound.message.find("not an int parameter"), std::string::npos);
  parseError(R"({"name": "a", "passes": [
    { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "max": 0 } },
    { "name": "q", "shader": "a.hlsl", "inputs": ["p"] } ]})");
  parseError(R"({"name": "a", "passes": [
    { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "check_every": 1 } },
    { "name": "q", "shader": "a.hlsl", "inputs": ["p"] } ]})");
  parseError(R"({"name": "a", "passes": [
    { "name": "p", "shader": "a.hlsl", "inputs": ["input"], "repeat": { "max": 2 } },
    { "name": "q", "shader": "a.hlsl", "inputs": ["previous:p"] } ]})");
}

TEST(Registry, FindsEffectFilesOnTheSearchPath) {
  static const uint32_t vs[1] = {0};
  Registry registry(vs, vs);
  registry.addSearchPath(kEffectsDir);
  auto def = registry.load("copy");
  ASSERT_TRUE(def.ok()) << def.error().describe();
  EXPECT_EQ((*def)->desc.name, "copy");
  auto again = registry.load("copy");
  ASSERT_TRUE(again.ok());
  EXPECT_EQ(def->get(), again->get()) << "loaded definitions are cached";
}

TEST(Registry, TheDocumentedExampleLoads) {
  Registry registry = Registry::withBuiltins();
  registry.addSearchPath(kEffectsDir);
  auto def = registry.load("vignette");
  ASSERT_TRUE(def.ok()) << def.error().describe();
  EXPECT_EQ((*def)->desc.params.size(), 2u);
}

TEST(Registry, UnknownNameListsWhatExists) {
  Registry registry = Registry::withBuiltins();
  auto r = registry.load("sepiaa");
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::UnknownEffect);
  EXPECT_NE(r.error().message.find("sepia"), std::string::npos);
}

TEST(Registry, WrongExtensionOnTheSearchPathIsRefused) {
  Registry registry = Registry::withBuiltins();
  registry.addSearchPath(kEffectsDir);
  auto r = registry.load("wrong_ext");
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::WrongExtension);
}

TEST(Registry, WrongExtensionOfAPathIsRefused) {
  Registry registry = Registry::withBuiltins();
  auto r = registry.load(kEffectsDir + "/wrong_ext.fx");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::WrongExtension);
}

TEST(Registry, MissingFileIsRefused) {
  Registry registry = Registry::withBuiltins();
  auto r = registry.load(kEffectsDir + "/absent.pfx");
  ASSERT_FALSE(r.ok());
  EXPECT_EQ(r.error().code, ErrorCode::FileNotFound);
}

TEST(Registry, HlslCompileErrorNamesTheShaderLine) {
  Registry registry = Registry::withBuiltins();
  registry.addSearchPath(kEffectsDir);
  auto r = registry.load("broken");
  ASSERT_FALSE(r.ok());
  std::cout << "  error seen: " << r.error().describe() << "\n";
  EXPECT_EQ(r.error().code, ErrorCode::CompileError);
  EXPECT_NE(r.error().where.file.find("broken.hlsl"), std::string::npos);
  EXPECT_EQ(r.error().where.line, 7);
  EXPECT_EQ(r.error().where.column, 24);
}

TEST(Registry, BuiltinsAreListedWithTheirParameters) {
  Registry registry = Registry::withBuiltins();
  auto list = registry.available();
  ASSERT_GE(list.size(), 2u);
  EXPECT_EQ(list[0].name, "monochrome");
  EXPECT_EQ(list[1].name, "sepia");
  EXPECT_EQ(list[1].params.size(), 4u);
  for (const auto& name : {"monochrome", "sepia"}) {
    auto def = registry.load(name);
    EXPECT_TRUE(def.ok()) << name << ": " << def.error().describe();
  }
}

TEST(LinkEffect, CbufferMembersMustBeParameters) {
  auto desc = parseEffectDescription("x.pfx", R"({"name": "x", "passes": [{"name": "p", "shader": "x.hlsl", "inputs": ["input"]}]})");
  ASSERT_TRUE(desc.ok());
  auto shader = compileShader({"x.hlsl", R"(
cbuffer Params : register(b0) { float undeclared; };
Texture2D source : register(t0);
float4 main(float4 p : SV_Position) : SV_Target { return source.Load(int3(p.xy, 0)) * undeclared; })"});
  ASSERT_TRUE(shader.ok()) << shader.error().describe();
  auto linked = linkEffect(*desc, {*shader});
  ASSERT_FALSE(linked.ok());
  std::cout << "  error seen: " << linked.error().describe() << "\n";
  EXPECT_EQ(linked.error().code, ErrorCode::BindingError);
}

TEST(LinkEffect, TexturesNeedDeclaredInputs) {
  auto desc = parseEffectDescription("x.pfx", R"({"name": "x", "passes": [{"name": "p", "shader": "x.hlsl"}]})");
  ASSERT_TRUE(desc.ok());
  auto shader = compileShader({"x.hlsl", R"(
Texture2D source : register(t0);
float4 main(float4 p : SV_Position) : SV_Target { return source.Load(int3(p.xy, 0)); })"});
  ASSERT_TRUE(shader.ok());
  auto linked = linkEffect(*desc, {*shader});
  ASSERT_FALSE(linked.ok());
  EXPECT_EQ(linked.error().code, ErrorCode::BindingError);
}
