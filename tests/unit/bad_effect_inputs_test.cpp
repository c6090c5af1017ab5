// Bad effect files and parameter values, as a hostile or careless user writes
// them, each loaded through the registry (or set on a chain on the null
// device) and expected to give one error of the stated code. Its rows (case,
// code, message) go into docs/testing.md's bad-input table
// (tests/support/bad_input_rows.hpp says how that table is made and checked).
#include <gtest/gtest.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <functional>
#include <iostream>
#include <sstream>

#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"
#include "postfx/registry.hpp"
#include "support/bad_input_rows.hpp"
#include "unit/effect_file_text.hpp"

using namespace postfx;
namespace fs = std::filesystem;

namespace {

const std::string& kCopy = postfx::testing::kCopyShader;

std::string pass(const std::string& shader, const std::string& extra = "") {
  return R"({"name": "p", "shader": ")" + shader + R"(", "inputs": ["input"])" + extra + "}";
}
std::string effect(const std::string& name, const std::string& params, const std::string& passes) {
  return R"({"name": ")" + name + R"(", "parameters": {)" + params + R"(}, "passes": [)" + passes + "]}";
}

struct Case {
  std::string kind;  // "effect file" or "parameter"
  std::string what;
  ErrorCode code;
  // Writes what it needs into `dir` and returns the error the library gave.
  std::function<Error(const fs::path& dir, Registry& registry)> run;
};

void write(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// A case that writes `files` ("name" → text, into the folder) and loads `load`.
Case loading(std::string what, ErrorCode code, std::vector<std::pair<std::string, std::string>> files, std::string load) {
  return {"effect file", std::move(what), code, [files = std::move(files), load = std::move(load)](const fs::path& dir, Registry& r) {
            for (const auto& [name, text] : files) write(dir / name, text);
            auto def = r.load(load);
            return def.ok() ? Error{} : def.error();
          }};
}

// A case that inserts built-in `effect` on the null device and sets `name`.
Case setting(std::string what, ErrorCode code, std::string effectName, std::string name, ParamValue value) {
  return {"parameter", std::move(what), code, [=](const fs::path&, Registry& r) {
            NullDevice device;
            Chain chain(device, r);
            auto h = chain.insert(effectName);
            if (!h) return h.error();
            Status s = chain.setParam(*h, name, value);
            return s.ok() ? Error{} : s.error();
          }};
}

std::vector<Case> cases() {
  const std::string c = R"("shader": "c.hlsl")";
  std::vector<Case> out = {
      loading("not JSON", ErrorCode::ParseError, {{"a.pfx", "{\"name\": \"a\",\n \"passes\": [}"}}, "a"),
      loading("an unknown key", ErrorCode::ParseError, {{"a.pfx", R"({"name": "a", "pases": []})"}}, "a"),
      loading("no passes", ErrorCode::ParseError, {{"a.pfx", R"({"name": "a"})"}}, "a"),
      loading("a pass without a shader", ErrorCode::ParseError,
              {{"a.pfx", R"({"name": "a", "passes": [{"name": "p", "inputs": ["input"]}]})"}}, "a"),
      loading("two passes of one name", ErrorCode::ParseError,
              {{"a.pfx", effect("a", "", pass("c.hlsl") + "," + pass("c.hlsl"))}, {"c.hlsl", kCopy}}, "a"),
      loading("an input no pass makes", ErrorCode::ParseError,
              {{"a.pfx", R"({"name": "a", "passes": [{"name": "p", "shader": "c.hlsl", "inputs": ["nowhere"]}]})"},
               {"c.hlsl", kCopy}},
              "a"),
      loading("an unknown parameter type", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("g": {"type": "double", "default": 1})", pass("c.hlsl"))}}, "a"),
      loading("an enum default that is not a choice", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("m": {"type": "enum", "choices": ["x"], "default": "y"})", pass("c.hlsl"))}}, "a"),
      loading("min above max", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("g": {"type": "float", "default": 1, "min": 2, "max": 0})", pass("c.hlsl"))}}, "a"),
      loading("a default outside [min, max]", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("g": {"type": "float", "default": 5, "min": 0, "max": 1})", pass("c.hlsl"))}}, "a"),
      loading("an int default of 2^64 − 1", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("n": {"type": "int", "default": 18446744073709551615})", pass("c.hlsl"))}}, "a"),
      loading("a number beyond double range", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("g": {"type": "float", "default": 1e400})", pass("c.hlsl"))}}, "a"),
      loading("a parameter named like a runtime uniform", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("pfx_time": {"type": "float", "default": 0})", pass("c.hlsl"))}}, "a"),
      loading("a parameter name that is not an identifier", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("2x": {"type": "float", "default": 0})", pass("c.hlsl"))}}, "a"),
      loading("a 100,000-character effect name", ErrorCode::ParseError,
              {{"a.pfx", effect(std::string(100000, 'a'), "", pass("c.hlsl"))}}, "a"),
      loading("JSON nested 200,000 deep", ErrorCode::ParseError,
              {{"a.pfx", "{\"name\": \"a\", \"x\": " + std::string(200000, '[') + std::string(200000, ']') + "}"}}, "a"),
      loading("divide_by an enum with the choice \"inf\"", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("by": {"type": "enum", "choices": ["1", "inf"], "default": "1"})",
                                pass("c.hlsl", R"(, "size": {"divide_by": "by"})"))}},
              "a"),
      loading("a fixed size of 100000 x 100000", ErrorCode::ParseError,
              {{"a.pfx", effect("a", "", pass("c.hlsl", R"(, "size": {"fixed": [100000, 100000]})"))}}, "a"),
      loading("a repeat bound of a million", ErrorCode::ParseError,
              {{"a.pfx", R"({"name": "a", "passes": [{"name": "p", "shader": "c.hlsl", "inputs": ["input"],)"
                         R"( "repeat": {"max": 1000000}}, {"name": "q", "shader": "c.hlsl", "inputs": ["p"]}]})"}},
              "a"),
      loading("a file parameter defaulting to /etc/passwd", ErrorCode::ParseError,
              {{"a.pfx", effect("a", R"("f": {"type": "file", "default": "/etc/passwd"})", pass("c.hlsl"))}}, "a"),
      loading("ordered parameters whose defaults disagree", ErrorCode::ParseError,
              {{"a.pfx", R"({"name": "a", "parameters": {"lo": {"type": "float", "default": 2}, "hi": {"type": "float", "default": 1}},)"
                         R"( "ordered": [["lo", "hi"]], "passes": [)" + pass("c.hlsl") + "]}"}},
              "a"),
      loading("a shader that does not exist", ErrorCode::FileNotFound, {{"a.pfx", effect("a", "", pass("none.hlsl"))}}, "a"),
      loading("a shader by absolute path", ErrorCode::FileNotFound, {{"a.pfx", effect("a", "", pass("/etc/secret.hlsl"))}}, "a"),
      {"effect file", "a shader up and out with ..", ErrorCode::FileNotFound,
       [](const fs::path& dir, Registry& r) {
         write(dir.parent_path() / ("outside_" + dir.filename().string() + ".hlsl"), kCopy);
         write(dir / "a.pfx", effect("a", "", pass("../outside_" + dir.filename().string() + ".hlsl")));
         auto d = r.load("a");
         return d.ok() ? Error{} : d.error();
       }},
      {"effect file", "a shader that is a link to /dev/zero", ErrorCode::FileNotFound,
       [](const fs::path& dir, Registry& r) {
         fs::create_symlink("/dev/zero", dir / "z.hlsl");
         write(dir / "a.pfx", effect("a", "", pass("z.hlsl")));
         auto d = r.load("a");
         return d.ok() ? Error{} : d.error();
       }},
      {"effect file", "a shader that is a FIFO", ErrorCode::FileNotFound,
       [](const fs::path& dir, Registry& r) {
         ::mkfifo((dir / "f.hlsl").c_str(), 0600);
         write(dir / "a.pfx", effect("a", "", pass("f.hlsl")));
         auto d = r.load("a");
         return d.ok() ? Error{} : d.error();
       }},
      {"effect file", "effect files in a symlink loop", ErrorCode::FileNotFound,
       [](const fs::path& dir, Registry& r) {
         fs::create_symlink("b.pfx", dir / "a.pfx");
         fs::create_symlink("a.pfx", dir / "b.pfx");
         auto d = r.load("a");
         return d.ok() ? Error{} : d.error();
       }},
      loading("an effect file over 1 MiB", ErrorCode::InvalidArgument,
              {{"a.pfx", effect("a", "", pass("c.hlsl")) + std::string(1 << 20, ' ')}}, "a"),
      loading("a shader over 4 MiB", ErrorCode::InvalidArgument,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))}, {"c.hlsl", kCopy + std::string(4 << 20, '\n')}}, "a"),
      loading("an effect file with another extension", ErrorCode::WrongExtension, {{"a.fx", "{}"}}, "a"),
      loading("an unknown effect name", ErrorCode::UnknownEffect, {}, "no_such_effect"),
      loading("HLSL that does not compile", ErrorCode::CompileError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))},
               {"c.hlsl", "Texture2D source : register(t0);\nfloat4 main(float4 p : SV_Position) : SV_Target {\n  return undefined_name;\n}\n"}},
              "a"),
      loading("a self-include", ErrorCode::CompileError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))}, {"c.hlsl", "#include \"c.hlsl\"\n" + kCopy}}, "a"),
      loading("an include cycle", ErrorCode::CompileError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))}, {"c.hlsl", "#include \"x.hlsli\"\n" + kCopy},
               {"x.hlsli", "#include \"y.hlsli\"\n"}, {"y.hlsli", "#include \"x.hlsli\"\n"}},
              "a"),
      {"effect file", "an include that leaves the folder", ErrorCode::CompileError,
       [](const fs::path& dir, Registry& r) {
         write(dir.parent_path() / ("outside_" + dir.filename().string() + ".hlsli"), "// not the effect's\n");
         write(dir / "a.pfx", effect("a", "", pass("c.hlsl")));
         write(dir / "c.hlsl", "#include \"../outside_" + dir.filename().string() + ".hlsli\"\n" + kCopy);
         auto d = r.load("a");
         return d.ok() ? Error{} : d.error();
       }},
      loading("a missing include", ErrorCode::CompileError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))}, {"c.hlsl", "#include \"missing.hlsli\"\n" + kCopy}}, "a"),
      loading("[unroll] of 100,000 iterations", ErrorCode::CompileError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))},
               {"c.hlsl", "Texture2D source : register(t0);\nfloat4 main(float4 p : SV_Position) : SV_Target {\n"
                          "  float4 c = source.Load(int3(p.xy, 0));\n"
                          "  [unroll] for (int i = 0; i < 100000; ++i) c = c * 0.999 + 0.001;\n  return c;\n}\n"}},
              "a"),
      loading("a texture past register(t15)", ErrorCode::BindingError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))},
               {"c.hlsl", "Texture2D source : register(t0);\nTexture2D far : register(t16);\n"
                          "float4 main(float4 p : SV_Position) : SV_Target {\n"
                          "  return source.Load(int3(p.xy, 0)) + far.Load(int3(p.xy, 0));\n}\n"}},
              "a"),
      loading("two render targets", ErrorCode::LintError,
              {{"a.pfx", effect("a", "", pass("c.hlsl"))},
               {"c.hlsl", "Texture2D source : register(t0);\nstruct O { float4 a : SV_Target0; float4 b : SV_Target1; };\n"
                          "O main(float4 p : SV_Position) { O o; o.a = o.b = source.Load(int3(p.xy, 0)); return o; }\n"}},
              "a"),
      loading("a parameter no shader reads", ErrorCode::BindingError,
              {{"a.pfx", effect("a", R"("unused": {"type": "float", "default": 0})", pass("c.hlsl"))}, {"c.hlsl", kCopy}},
              "a"),
      setting("an unknown parameter", ErrorCode::UnknownParameter, "sepia", "no_such", 1.0),
      setting("a float given as text", ErrorCode::WrongType, "sepia", "i", std::string("strong")),
      setting("a value above max", ErrorCode::OutOfRange, "gaussian_blur", "sigma", 1e9),
      setting("NaN", ErrorCode::OutOfRange, "gaussian_blur", "sigma", std::nan("")),
      setting("an enum value that is not a choice", ErrorCode::OutOfRange, "tonemap", "curve", std::string("magic")),
      setting("canny low_threshold above high_threshold", ErrorCode::OutOfRange, "canny", "low_threshold", 0.9),
      setting("a LUT file that does not exist", ErrorCode::FileNotFound, "lut", "file", std::string("/nonexistent/grade.cube")),
  };
  (void)c;
  return out;
}

}  // namespace

TEST(BadEffectInputs, EachGetsItsError) {
  const fs::path root = fs::temp_directory_path() / ("postfx_bad_inputs_" + std::to_string(::getpid()));
  std::vector<postfx::testing::BadInputRow> rows;
  size_t n = 0;
  for (const Case& c : cases()) {
    const fs::path dir = root / std::to_string(n++);
    fs::remove_all(dir);
    fs::create_directories(dir);
    Registry registry = Registry::withBuiltins();
    registry.addSearchPath(dir);
    const Error e = c.run(dir, registry);
    EXPECT_EQ(e.code, c.code) << c.what << ": " << (e.message.empty() ? "accepted" : e.describe());
    EXPECT_FALSE(e.message.empty()) << c.what << " was accepted";
    // The test's folders as DIR and ROOT, so the table does not change between runs.
    using postfx::testing::replaceAll;
    const std::string message = replaceAll(replaceAll(e.describe(), dir.string(), "DIR"), root.string(), "ROOT");
    std::cout << "  " << c.what << ": " << message << "\n";
    rows.push_back({c.kind, c.what, toString(c.code), message});
  }
  fs::remove_all(root);
  EXPECT_TRUE(postfx::testing::writeBadInputRows("effect", rows));
}
