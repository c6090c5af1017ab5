// A content-keyed cache of compiled shaders (compileShader's results), in
// memory and optionally on disk (file stamps: file_stamp.hpp).
// Not thread-safe (like the Registry that owns one).
//
// Keying, in two steps because the included texts are known only after a
// compile has resolved the #includes:
//   key = FNV-1a-64(compiler tag, text, language, stage, entry, optimize,
//         defines) —
//         independent of the shader's path;
//   an entry stores, per #include the compile resolved, the name as written,
//   which file included it and the FNV-1a-64 of the text it got.
// A lookup re-resolves those includes (same resolver, relative to the current
// shader's path) and is a hit only if every text hashes the same. So the
// words returned equal what compileShader would produce now, and two effects
// with the same shader text compile once. One entry per key: the same text
// whose includes resolve differently in two folders recompiles alternately.
//
// Disk (optional): one file per key, "<16 hex digits>.pfxspv" — magic, format
// version, key, include records, reflection, SPIR-V words, then an FNV-1a-64
// of everything before. A file that is truncated, corrupt, from another
// format/compiler or whose includes no longer match is a miss and is
// rewritten; writes go to a temporary file renamed into place, so readers
// never see half a file. Disk errors never fail a compile.
#pragma once

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "postfx/compiler.hpp"
#include "postfx/effect.hpp"
#include "postfx/file_stamp.hpp"
#include "postfx/registry.hpp"

namespace postfx {

class ShaderCache {
 public:
  using Stats = ShaderCacheStats;  // memory hits, disk hits, compilations (registry.hpp)
  // A compiled shader and the stamps of the include files it read from disk
  // (built-in postfx/ headers have none: they change only with the library).
  struct Compiled {
    CompiledShader shader;
    std::vector<FileStamp> includeStamps;
  };

  // Bump when anything on the compile path changes its output for the same
  // input; it (with glslang's and SPIRV-Tools' versions) is part of every key.
  static constexpr const char* kCompilerTag = "postfx-compile-1";
  static const std::string& compilerVersion();

  // Empty: memory only. The folder is created on first write.
  void setDiskDirectory(std::filesystem::path dir) { diskDir_ = std::move(dir); }
  const std::filesystem::path& diskDirectory() const { return diskDir_; }

  // compileShader(source, options), served from memory or disk when the
  // texts (main and included) are the ones compiled before. Includes resolve
  // through options.resolveInclude, or by compileShader's default rule (the
  // includer's folder, then the built-in postfx/ headers). `dependencies` of
  // the result are the current paths. A failed compile is remembered in
  // memory (per key and path, with the includes it resolved and those it did
  // not find): the same text with the same includes returns the same error
  // without compiling (a broken shader polled by hot reload compiles once).
  // A compile with a refused include is not remembered.
  Result<Compiled> compile(const ShaderSource& source, const CompileOptions& options = {});

  const Stats& stats() const { return stats_; }

  // The cache file for a key (exposed for tests and tools).
  std::filesystem::path diskPath(uint64_t key) const;
  static uint64_t keyOf(const ShaderSource& source, const CompileOptions& options);

  // One #include a compile resolved: `includer` 0 is the main source, i > 0
  // the (i-1)th include record.
  struct IncludeRecord {
    std::string name;
    uint32_t includer = 0;
    uint64_t textHash = 0;
    bool missing = false;  // not found (failed compiles only; never on disk)
  };
  struct Entry {
    std::vector<uint32_t> spirv;
    ShaderReflection reflection;
    std::vector<IncludeRecord> includes;
  };
  // The disk format (shader_cache_file.cpp). decode: nullopt unless the bytes
  // are a complete, intact entry of this format for `key`.
  static std::string encodeEntry(uint64_t key, const Entry& entry);
  static std::optional<Entry> decodeEntry(uint64_t key, std::string_view bytes);

 private:
  std::optional<Compiled> validate(const Entry& entry, const ShaderSource& source,
                                   const CompileOptions& options) const;
  bool sameIncludes(const std::vector<IncludeRecord>& includes, const ShaderSource& source,
                    const CompileOptions& options) const;
  std::optional<Entry> readDisk(uint64_t key) const;
  void writeDisk(uint64_t key, const Entry& entry) const;

  std::filesystem::path diskDir_;
  std::unordered_map<uint64_t, Entry> memory_;
  struct Failure {
    std::vector<IncludeRecord> includes;
    Error error;
  };
  std::unordered_map<std::string, Failure> failures_;  // by key and source path
  Stats stats_;
};

}  // namespace postfx
