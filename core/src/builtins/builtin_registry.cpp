// Registry::withBuiltins(): the catalogue compiled into the library. The
// effect list and the SPIR-V come from sources generated at build time
// (shaders_src/CMakeLists.txt, tool postfx-shaderc).
#include "builtins/builtin_catalogue.hpp"
#include "postfx/registry_internals.hpp"

namespace postfx {

Registry Registry::withBuiltins() {
  Registry registry(builtin::fullscreenVertexShader(), builtin::positionOnlyVertexShader());
  for (const BuiltinEffect& effect : builtin::catalogue()) registry.addBuiltin(effect);
  RegistryAccess::setChainShaders(registry, {builtin::changedPixelsCountShader(), builtin::changedPixelsSumShader()});
  return registry;
}

}  // namespace postfx
