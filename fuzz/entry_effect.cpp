#include <cstdlib>
#include <string>
#include <vector>

#include "fuzz_entries.hpp"
#include "postfx/compiler.hpp"
#include "postfx/effect.hpp"

namespace postfx::fuzz {
namespace {

// A one-input copy shader, compiled once: the linker checks every fuzzed
// description against it (its inputs, parameters and cbuffer must agree), so
// the description's half of linking runs for every input that parses.
const CompiledShader& copyShader() {
  static const CompiledShader shader = [] {
    ShaderSource source;
    source.path = "fuzz_copy.hlsl";
    source.text =
        "Texture2D source : register(t0);\n"
        "float4 main(float4 p : SV_Position) : SV_Target { return source.Load(int3(p.xy, 0)); }\n";
    auto compiled = compileShader(source);
    if (!compiled) std::abort();  // the fixture itself must compile
    return std::move(*compiled);
  }();
  return shader;
}

}  // namespace

void effectEntry(const uint8_t* data, size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  auto desc = parseEffectDescription("fuzz.pfx", text);
  if (!desc) {
    if (desc.error().message.empty()) std::abort();  // every refusal says why
    return;
  }
  const size_t passes = desc->passes.size();
  if (passes == 0) std::abort();  // a description that parsed has a pass
  std::vector<CompiledShader> shaders(passes, copyShader());
  auto linked = linkEffect(std::move(*desc), std::move(shaders));
  if (!linked && linked.error().message.empty()) std::abort();
  if (linked) (void)defaultValues((*linked)->desc);
}

}  // namespace postfx::fuzz
