// The effects a chain can insert, by name: the built-ins (embedded at build
// time) and effect files (.pfx) found on a search path. Not thread-safe.
#pragma once

#include <filesystem>
#include <map>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/effect.hpp"

namespace postfx {

// A built-in effect as embedded by the build: its description text and one
// precompiled SPIR-V module per pass, in pass order.
struct BuiltinEffect {
  std::string_view name;
  std::string_view descriptionJson;
  std::vector<std::span<const uint32_t>> passSpirv;
};

struct EffectSummary {
  std::string name;
  std::string description;
  std::string origin;             // "built-in" or the effect file's path
  std::vector<ParamDesc> params;
};

class Registry {
 public:
  // A registry with no effects and no search path (see withBuiltins()).
  // `vertexSpirv`: the full-screen vertex shader writing TEXCOORD0;
  // `positionOnlySpirv`: the same without it, for passes that read only
  // SV_Position (so no stage writes what the next does not read).
  Registry(std::span<const uint32_t> vertexSpirv, std::span<const uint32_t> positionOnlySpirv);
  // The built-in catalogue, no search path.
  static Registry withBuiltins();

  void addBuiltin(BuiltinEffect effect);
  // Folders searched, in order, for "<name>.pfx" after the built-ins.
  void addSearchPath(std::filesystem::path folder);

  // Built-ins first, then valid effect files on the search path.
  std::vector<EffectSummary> available() const;

  // Resolves `nameOrPath` and returns the compiled, linked effect:
  // - a name ("sepia") is a built-in, else "<folder>/<name>.pfx" on the search
  //   path; a same-named file with another extension gives WrongExtension,
  //   nothing gives UnknownEffect (listing what exists);
  // - a path (contains '/' or an extension) must end in .pfx (WrongExtension)
  //   and exist (FileNotFound).
  // Definitions are cached per resolved file; compiling happens on first load.
  Result<std::shared_ptr<const EffectDefinition>> load(std::string_view nameOrPath);

  // The full-screen vertex shader for a pass (see the constructor).
  std::span<const uint32_t> vertexShader(bool writesTexcoord) const {
    return writesTexcoord ? vertexSpirv_ : positionOnlySpirv_;
  }

 private:
  Result<std::shared_ptr<const EffectDefinition>> loadBuiltin(const BuiltinEffect& builtin);
  Result<std::shared_ptr<const EffectDefinition>> loadFile(const std::filesystem::path& path);

  std::span<const uint32_t> vertexSpirv_;
  std::span<const uint32_t> positionOnlySpirv_;
  std::vector<BuiltinEffect> builtins_;
  std::vector<std::filesystem::path> searchPath_;
  std::map<std::string, std::shared_ptr<const EffectDefinition>> cache_;
};

}  // namespace postfx
