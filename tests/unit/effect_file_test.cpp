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

// A parameter named like a reserved uniform is a ParseError that says why
// and points at that name: its line and column are where the key is written
// (checked on two names at two places), and the message names the parameter
// and the rule ("starting with 'pfx_' are reserved").
TEST(EffectFile, ReservedParameterNamesAreRefused) {
  struct Case {
    std::string name, text;
  };
  const Case cases[] = {
      {"pfx_time", R"({"name": "a", "parameters": {"pfx_time": {"type": "float", "default": 0}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})"},
      {"pfx_output_size", R"({"name": "a", "parameters": {
      "gain": {"type": "float", "default": 1},
      "pfx_output_size": {"type": "float2", "default": [0, 0]}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})"},
  };
  for (const Case& c : cases) {
    const Error e = parseError(c.text);
    EXPECT_EQ(e.code, ErrorCode::ParseError) << c.name;
    EXPECT_NE(e.message.find("'pfx_'"), std::string::npos) << e.describe();
    EXPECT_NE(e.message.find("reserved"), std::string::npos) << e.describe();
    EXPECT_NE(e.message.find("parameter '" + c.name + "'"), std::string::npos) << e.describe();
    EXPECT_EQ(e.where.file, "fx/test.pfx") << e.describe();
    // The location is the reserved key itself.
    std::vector<std::string> lines;
    for (size_t at = 0, next; at <= c.text.size(); at = next + 1) {
      next = c.text.find('\n', at);
      if (next == std::string::npos) next = c.text.size();
      lines.push_back(c.text.substr(at, next - at));
    }
    ASSERT_GE(e.where.line, 1) << e.describe();
    ASSERT_LE(size_t(e.where.line), lines.size()) << e.describe();
    ASSERT_GE(e.where.column, 1) << e.describe();
    const std::string& line = lines[size_t(e.where.line - 1)];
    EXPECT_EQ(line.substr(size_t(e.where.column - 1), c.name.size() + 2), "\"" + c.name + "\"")
        << e.describe() << " points at: " << line.substr(size_t(e.where.column - 1));
  }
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

TEST(EffectFile, OrderedParametersAreChecked) {
  const std::string params = R"("parameters": { "lo": { "type": "float", "default": 0.2 },
                                                 "hi": { "type": "float", "default": 0.5 },
                                                 "mode": { "type": "enum", "choices": ["a", "b"], "default": "a" } },)";
  const std::string passes = R"("passes": [ { "name": "p", "shader": "a.hlsl", "inputs": ["input"] } ])";
  auto ok = parseEffectDescription("fx/a.pfx", R"({"name": "a", )" + params + R"( "ordered": [["lo", "hi"]], )" + passes + "}");
  ASSERT_TRUE(ok.ok()) << ok.error().describe();
  ASSERT_EQ(ok->ordered.size(), 1u);
  EXPECT_EQ(ok->params[ok->ordered[0].lower].name, "lo");
  EXPECT_EQ(ok->params[ok->ordered[0].upper].name, "hi");
  Error unknown = parseError(R"({"name": "a", )" + params + R"(
    "ordered": [["lo", "high"]], )" + passes + "}");
  EXPECT_EQ(unknown.where.line, 4);
  EXPECT_NE(unknown.message.find("'high' is not a float or int parameter"), std::string::npos);
  Error enumPair = parseError(R"({"name": "a", )" + params + R"( "ordered": [["lo", "mode"]], )" + passes + "}");
  EXPECT_NE(enumPair.message.find("'mode'"), std::string::npos);
  Error defaults = parseError(R"({"name": "a", )" + params + R"( "ordered": [["hi", "lo"]], )" + passes + "}");
  EXPECT_NE(defaults.message.find("defaults break the order: hi > lo"), std::string::npos);
  Error notPair = parseError(R"({"name": "a", )" + params + R"( "ordered": [["lo"]], )" + passes + "}");
  EXPECT_NE(notPair.message.find("two parameter names"), std::string::npos);
  parseError(R"({"name": "a", )" + params + R"( "ordered": [["lo", "lo"]], )" + passes + "}");
  parseError(R"({"name": "a", )" + params + R"( "ordered": {"lo": "hi"}, )" + passes + "}");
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
  auto def = registry.load("soft_vignette");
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

// float4x4 parameters: 16 numbers row by row, or 4 rows of 4; no default = identity.
TEST(EffectFile, Float4x4DefaultsAreRowByRow) {
  auto r = parseEffectDescription("fx/m.pfx", R"({"name": "m", "parameters": {
      "flat": { "type": "float4x4", "default": [1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11, 12, 13, 14, 15, 16] },
      "rows": { "type": "float4x4", "default": [[1, 2, 3, 4], [5, 6, 7, 8], [9, 10, 11, 12], [13, 14, 15, 16]],
                "min": -20, "max": [[20, 20, 20, 20], [20, 20, 20, 20], [20, 20, 20, 20], [20, 20, 20, 16]] },
      "none": { "type": "float4x4" } },
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  ASSERT_TRUE(r.ok()) << r.error().describe();
  EXPECT_EQ(r->params[0].type, ParamType::Float4x4);
  EXPECT_EQ(r->params[0].defaultValue, r->params[1].defaultValue);
  EXPECT_EQ(r->params[0].defaultValue[4], 5.0) << "element [1][0]";
  EXPECT_EQ(r->params[1].max[15], 16.0);
  EXPECT_EQ(r->params[1].min[9], -20.0) << "a number broadcasts";
  for (int i = 0; i < 16; ++i) EXPECT_EQ(r->params[2].defaultValue[size_t(i)], i % 5 == 0 ? 1.0 : 0.0) << i;
}

TEST(EffectFile, Float4x4ErrorsAreLocated) {
  Error count = parseError(R"({"name": "a", "parameters": {
  "m": {"type": "float4x4", "default": [1, 0, 0, 0, 0, 1, 0, 0]}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_EQ(count.where.line, 2);
  EXPECT_EQ(count.where.column, 29);
  EXPECT_NE(count.message.find("16 numbers"), std::string::npos);
  Error row = parseError(R"({"name": "a", "parameters": {
  "m": {"type": "float4x4", "default": [[1, 0, 0, 0], [0, 1, 0, 0], [0, 0, 1], [0, 0, 0, 1]]}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_EQ(row.where.line, 2);
  EXPECT_EQ(row.where.column, 69) << "the short row is located";
  Error type = parseError(R"({"name": "a", "parameters": {
  "m": {"type": "float4x4", "default": [1, 0, 0, 0, 0, 1, 0, 0, 0, 0, 1, 0, 0, 0, "0", 1]}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_EQ(type.where.line, 2);
  EXPECT_EQ(type.where.column, 83) << "the string element is located";
  Error range = parseError(R"({"name": "a", "parameters": {
  "m": {"type": "float4x4", "max": 0.5}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_EQ(range.where.line, 2) << "the identity default exceeds max 0.5";
  EXPECT_NE(range.message.find("[0][0]"), std::string::npos);
  Error unknown = parseError(R"({"name": "a", "parameters": {"m": {"type": "float3x3", "default": 0}},
    "passes": [{"name": "p", "shader": "a.hlsl"}]})");
  EXPECT_NE(unknown.message.find("float4x4"), std::string::npos) << "the known types are listed";
}

namespace {
Result<CompiledShader> compileMatrixShader(const std::string& declaration,
                                           ShaderLanguage language = ShaderLanguage::Hlsl) {
  if (language == ShaderLanguage::Glsl)
    return compileShader({"x.glsl", "#version 450\nlayout(binding = 0, std140) uniform Params { " + declaration +
                                        " };\nlayout(location = 0) out vec4 color;\n"
                                        "void main() { color = m * vec4(gl_FragCoord.xy, 0, 1); }\n",
                          ShaderLanguage::Glsl});
  return compileShader({"x.hlsl", "cbuffer Params : register(b0) { " + declaration + " };\n"
                                  "float4 main(float4 p : SV_Position) : SV_Target { return mul(m, float4(p.xy, 0, 1)); }\n"});
}
}  // namespace

TEST(LinkEffect, Float4x4MembersAreReflectedWithTheirLayout) {
  // HLSL's default column_major keeps m's columns contiguous, row_major its rows;
  // GLSL's default (column-major) keeps M's columns. The GPU test
  // (tests/gpu/matrix_param_test.cpp) checks the maths.
  struct Case {
    std::string declaration;
    ShaderLanguage language;
    bool rowsContiguous;
  } cases[] = {{"float4x4 m; float gain;", ShaderLanguage::Hlsl, false},
               {"column_major float4x4 m;", ShaderLanguage::Hlsl, false},
               {"row_major float4x4 m;", ShaderLanguage::Hlsl, true},
               {"mat4 m;", ShaderLanguage::Glsl, false},
               {"layout(row_major) mat4 m;", ShaderLanguage::Glsl, true}};
  for (const Case& c : cases) {
    auto shader = compileMatrixShader(c.declaration, c.language);
    ASSERT_TRUE(shader.ok()) << c.declaration << ": " << shader.error().describe();
    ASSERT_GE(shader->reflection.uniforms.size(), 1u);
    const UniformMember& m = shader->reflection.uniforms[0];
    EXPECT_EQ(m.type, UniformType::Float4x4) << c.declaration;
    EXPECT_EQ(m.size, 64u) << c.declaration;
    EXPECT_EQ(m.matrixRowsContiguous, c.rowsContiguous) << c.declaration;
  }
}

TEST(LinkEffect, OnlyFloat4x4MatricesPassTheLint) {
  const std::pair<const char*, const char*> cases[] = {
      {"float3x3 m;", "m[0][0]"}, {"float4x3 m;", "m[0][0]"}, {"float2x2 m;", "m[0][0]"}, {"float4x4 m[2];", "m[1][0][0]"}};
  for (const auto& [declaration, read] : cases) {
    auto shader = compileShader({"x.hlsl", std::string("cbuffer Params : register(b0) { ") + declaration +
                                               " };\nfloat4 main(float4 p : SV_Position) : SV_Target { return "
                                               "float4(" + read + ", 0, 0, 1); }\n"});
    ASSERT_FALSE(shader.ok()) << declaration;
    std::cout << "  " << declaration << " error seen: " << shader.error().describe() << "\n";
    EXPECT_EQ(shader.error().code, ErrorCode::BindingError) << declaration;
  }
  auto desc = parseEffectDescription("x.pfx", R"({"name": "x", "parameters": {"m": {"type": "float4", "default": 0}},
    "passes": [{"name": "p", "shader": "x.hlsl"}]})");
  ASSERT_TRUE(desc.ok());
  auto shader = compileMatrixShader("float4x4 m;");
  ASSERT_TRUE(shader.ok());
  auto linked = linkEffect(*desc, {*shader});
  ASSERT_FALSE(linked.ok()) << "a float4 parameter does not bind a float4x4 member";
  EXPECT_EQ(linked.error().code, ErrorCode::BindingError);
}
