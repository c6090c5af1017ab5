// The effects a chain can insert, by name: the built-ins (embedded at build
// time) and effect files (.pfx) found on a search path.
//
// Threading and lifetime: not thread-safe; one thread at a time may use a
// registry and every chain made with it (chains call into it on insert,
// reload and planning). A registry must outlive every chain made with it
// and every definition it returned is kept alive by its shared_ptr.
#pragma once

#include <cstdint>
#include <filesystem>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/export.hpp"
#include "postfx/params.hpp"

namespace postfx {

// An effect ready to instantiate: its description and compiled, linked
// passes (core/internal/postfx/effect.hpp; opaque to hosts).
struct EffectDefinition;

// A built-in effect as embedded by the build: its description text and one
// precompiled SPIR-V module per pass, in pass order.
struct BuiltinEffect {
  std::string_view name;
  std::string_view descriptionJson;
  std::vector<std::span<const uint32_t>> passSpirv;
  std::vector<std::string_view> passSource;  // each pass's shader text (for fusion)
};

struct EffectSummary {
  std::string name;
  std::string description;
  std::string origin;             // "built-in" or the effect file's path
  std::vector<ParamDesc> params;
  // Empty when the file parses and loading its name gives it. Otherwise why
  // not: its first error (located), or that a built-in of the same name
  // shadows it. Listing parses descriptions only; it compiles nothing.
  std::string problem;
};

// What a registry's shader cache did (memory, disk, compiles).
struct ShaderCacheStats {
  uint64_t memoryHits = 0;
  uint64_t diskHits = 0;
  uint64_t compilations = 0;  // calls into the compiler (failed ones too)
  uint64_t failureHits = 0;   // a remembered failure returned without compiling
};

class POSTFX_CORE_API Registry {
 public:
  // A registry with no effects and no search path (see withBuiltins()).
  // `vertexSpirv`: the full-screen vertex shader writing TEXCOORD0;
  // `positionOnlySpirv`: the same without it, for passes that read only
  // SV_Position (so no stage writes what the next does not read).
  Registry(std::span<const uint32_t> vertexSpirv, std::span<const uint32_t> positionOnlySpirv);
  // The built-in catalogue, no search path.
  static Registry withBuiltins();
  ~Registry();
  Registry(Registry&&) noexcept;
  Registry& operator=(Registry&&) noexcept;

  void addBuiltin(BuiltinEffect effect);
  // Folders searched, in order, for "<name>.pfx" after the built-ins.
  void addSearchPath(std::filesystem::path folder);
  // An effect file reads its shaders and #includes only under its own folder
  // and the search paths, as regular files, links followed (no absolute
  // path, no ".." or link out, no device or FIFO): anything else is a
  // FileNotFound / CompileError naming the path. true lifts this for effect
  // files the host trusts (docs/security.md). Default false.
  void allowPathsOutsideSearchPaths(bool allow) { unconfinedPaths_ = allow; }

  // Built-ins first, then every effect file on the search path: the broken
  // and the shadowed ones too, with their `problem` (never throws).
  std::vector<EffectSummary> available() const;

  // Resolves `nameOrPath` and returns the compiled, linked effect:
  // - a name ("sepia") is a built-in, else "<folder>/<name>.pfx" on the search
  //   path; a same-named file with another extension gives WrongExtension,
  //   nothing gives UnknownEffect (listing what exists);
  // - a path (contains '/' or an extension) must end in .pfx (WrongExtension)
  //   and exist (FileNotFound).
  // Definitions are cached per resolved file and validated on every load: if
  // the effect file and every shader and include it read are unchanged (see
  // fileUnchanged: mtime+size, then content hash), the same shared_ptr comes
  // back; otherwise the file is loaded again. Shaders go through the
  // content-keyed ShaderCache, so identical shader texts compile once.
  Result<std::shared_ptr<const EffectDefinition>> load(std::string_view nameOrPath);

  // Hot reload. nullopt when no file `current` was built from (its stamps:
  // the .pfx, its shaders, their includes) has changed content since it was
  // loaded — built-ins never change. Otherwise the effect file is loaded
  // again and the new definition returned (load() returns it from then on),
  // or the error (file:line:col) if the new version does not load; `current`
  // stays valid either way. Costs one stat per file when nothing changed.
  Result<std::optional<std::shared_ptr<const EffectDefinition>>> reloadIfChanged(const EffectDefinition& current);

  // Also keep compiled shaders in `dir` (created when first written), one
  // file per shader, so another Registry or process using the same folder
  // compiles nothing it has seen. Without it the cache is in memory only.
  void setDiskCache(std::filesystem::path dir);
  // Memory hits, disk hits and compilations of this registry's shader cache.
  const ShaderCacheStats& compileStats() const;

 private:
  POSTFX_INTERNAL Result<std::shared_ptr<const EffectDefinition>> loadBuiltin(const BuiltinEffect& builtin);
  POSTFX_INTERNAL Result<std::shared_ptr<const EffectDefinition>> loadFile(const std::filesystem::path& path);
  POSTFX_INTERNAL Result<std::shared_ptr<const EffectDefinition>> compileFile(const std::filesystem::path& path);

  // The shader cache, cached definitions, the vertex shaders and the chain's
  // own shaders (core/internal/postfx/registry_internals.hpp), and what only
  // the chain reaches through them.
  struct POSTFX_INTERNAL Internals;
  friend struct RegistryAccess;

  std::vector<BuiltinEffect> builtins_;
  std::vector<std::filesystem::path> searchPath_;
  bool unconfinedPaths_ = false;
  std::unique_ptr<Internals> in_;
};

}  // namespace postfx
