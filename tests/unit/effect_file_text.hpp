// Texts the effect-file unit tests write to disk: a one-pass copy shader and
// the smallest effect file that runs it.
#pragma once

#include <string>

namespace postfx::testing {

inline const std::string kCopyShader =
    "Texture2D source : register(t0);\n"
    "float4 main(float4 p : SV_Position) : SV_Target { return source.Load(int3(p.xy, 0)); }\n";

// {"name": name, "passes": [one pass "p" running `shader` on the input]}
inline std::string effectJson(const std::string& name, const std::string& shader) {
  return R"({"name": ")" + name + R"(", "passes": [{"name": "p", "shader": ")" + shader + R"(", "inputs": ["input"]}]})";
}

}  // namespace postfx::testing
