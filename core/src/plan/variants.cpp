// Pass variants (see plan/variants.hpp).
#include "plan/variants.hpp"

#include <algorithm>

namespace postfx {

Result<VariantCache::Choice> VariantCache::choose(const EffectState& effect, size_t pass,
                                                  const ShaderCompiler& compile) {
  const EffectDefinition& def = *effect.def;
  const CompiledPass& own = def.passes[pass];
  if (own.desc.defines.empty()) return Choice{&own, nullptr};
  std::vector<ShaderDefine> defines = passDefines(def.desc, own.desc, *effect.values);
  if (defines == own.defines) return Choice{&own, nullptr};
  for (const Entry& e : entries_)
    if (e.def == &def && e.pass == pass && e.defines == defines) return Choice{e.variant.get(), e.variant};
  CompileOptions options;
  options.defines = defines;
  auto compiled = compile({own.sourcePath, own.sourceText, own.desc.language, ShaderStage::Fragment, own.desc.entry},
                          options);
  if (!compiled) return compiled.error();
  auto linked = linkPass(def.desc, pass, std::move(*compiled), defines);
  if (!linked) return linked.error();
  auto variant = std::make_shared<const CompiledPass>(std::move(*linked));
  entries_.push_back({&def, pass, std::move(defines), variant});
  return Choice{variant.get(), variant};
}

void VariantCache::dropStale(std::span<const EffectState> live) {
  std::erase_if(entries_, [&](const Entry& e) {
    return std::none_of(live.begin(), live.end(), [&](const EffectState& s) { return s.def == e.def; });
  });
}

}  // namespace postfx
