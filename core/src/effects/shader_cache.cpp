// ShaderCache: lookup, include replay, compile-and-store, disk files. See
// shader_cache.hpp for the contracts; the disk encoding is in
// shader_cache_file.cpp.
#include "postfx/shader_cache.hpp"

#include <spirv-tools/libspirv.h>

#include <cstdio>
#include <fstream>
#include <random>
#include <sstream>
#if __has_include(<glslang/build_info.h>)
#include <glslang/build_info.h>
#endif

namespace postfx {
namespace fs = std::filesystem;

namespace {

// Hashes a length-prefixed field, so ("ab","c") and ("a","bc") differ.
uint64_t mix(uint64_t h, std::string_view field) {
  const uint64_t n = field.size();
  h = fnv1a64(std::string_view(reinterpret_cast<const char*>(&n), sizeof n), h);
  return fnv1a64(field, h);
}

// What a compile or a replay resolved: per include, its path and (when it was
// a file on disk) its stamp, taken before the read.
struct Resolved {
  std::vector<std::string> paths;  // by include record
  std::vector<FileStamp> stamps;
};

// Resolves like compileShader: `custom` if set, else the includer's folder
// then the built-in postfx/ headers. Records into `out`.
std::optional<IncludedFile> resolveInclude(const CompileOptions& options, const std::string& name,
                                           const std::string& includer, Resolved& out) {
  const IncludeResolver& custom = options.resolveInclude;
  std::optional<IncludedFile> file;
  std::optional<FileStamp> stamp;
  if (custom) {
    file = custom(name, includer);
    if (file) stamp = statFile(file->path);  // a custom resolver reads first: best effort
  } else {
    const fs::path candidate = (fs::path(includer).parent_path() / name).lexically_normal();
    if (options.includeGuard)
      if (auto problem = options.includeGuard(candidate, name))
        return IncludedFile{"", "#include " + *problem};  // a refusal (see IncludeGuard)
    if (auto s = readStamped(candidate)) {
      stamp = s->stamp;
      file = IncludedFile{candidate.string(), std::move(s->text)};
    } else {
      file = builtinInclude(name);
    }
  }
  if (!file) return std::nullopt;
  if (stamp) {
    stamp->path = file->path;
    stamp->contentHash = fnv1a64(file->text);
    out.stamps.push_back(std::move(*stamp));
  }
  out.paths.push_back(file->path);
  return file;
}

// The includer's index for a record: 0 for the main source, i+1 for include i.
uint32_t includerIndex(const std::string& includer, const ShaderSource& source, const Resolved& seen) {
  if (includer.empty() || includer == source.path) return 0;
  for (size_t i = seen.paths.size(); i-- > 0;)
    if (seen.paths[i] == includer) return uint32_t(i + 1);
  return 0;
}

}  // namespace

const std::string& ShaderCache::compilerVersion() {
  static const std::string version = [] {
    std::string v = kCompilerTag;
#ifdef GLSLANG_VERSION_MAJOR
    v += " glslang " + std::to_string(GLSLANG_VERSION_MAJOR) + "." + std::to_string(GLSLANG_VERSION_MINOR) + "." +
         std::to_string(GLSLANG_VERSION_PATCH) + GLSLANG_VERSION_FLAVOR;
#endif
    v += std::string(" ") + spvSoftwareVersionString();
    return v;
  }();
  return version;
}

uint64_t ShaderCache::keyOf(const ShaderSource& source, const CompileOptions& options) {
  uint64_t h = mix(kFnv1a64Offset, compilerVersion());
  h = mix(h, source.text);
  const char flags[3] = {char(source.language), char(source.stage), char(options.optimize)};
  h = mix(h, std::string_view(flags, sizeof flags));
  h = mix(h, source.entry);
  for (const ShaderDefine& d : options.defines) h = mix(mix(h, d.name), d.value);
  return h;
}

fs::path ShaderCache::diskPath(uint64_t key) const {
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(key));
  return diskDir_ / (std::string(hex) + ".pfxspv");
}

std::optional<ShaderCache::Compiled> ShaderCache::validate(const Entry& entry, const ShaderSource& source,
                                                           const CompileOptions& resolve) const {
  Resolved seen;
  for (const IncludeRecord& inc : entry.includes) {
    if (inc.includer > seen.paths.size()) return std::nullopt;
    const std::string& from = inc.includer == 0 ? source.path : seen.paths[inc.includer - 1];
    auto file = resolveInclude(resolve, inc.name, from, seen);
    if (!file || file->path.empty() || fnv1a64(file->text) != inc.textHash) return std::nullopt;
  }
  Compiled out;
  out.shader.source = source.text;  // what compileShader would set
  out.shader.spirv = entry.spirv;
  out.shader.reflection = entry.reflection;
  out.shader.dependencies.push_back(source.path);
  for (auto& p : seen.paths) out.shader.dependencies.push_back(std::move(p));
  out.includeStamps = std::move(seen.stamps);
  return out;
}

Result<ShaderCache::Compiled> ShaderCache::compile(const ShaderSource& source, const CompileOptions& options) {
  const uint64_t key = keyOf(source, options);
  if (auto it = memory_.find(key); it != memory_.end()) {
    if (auto hit = validate(it->second, source, options)) {
      ++stats_.memoryHits;
      return std::move(*hit);
    }
  }
  if (auto entry = readDisk(key)) {
    if (auto hit = validate(*entry, source, options)) {
      ++stats_.diskHits;
      memory_[key] = std::move(*entry);
      return std::move(*hit);
    }
  }

  const std::string failureKey = std::to_string(key) + "\n" + source.path;
  if (auto f = failures_.find(failureKey); f != failures_.end()) {
    if (sameIncludes(f->second.includes, source, options)) {
      ++stats_.failureHits;
      return f->second.error;
    }
    failures_.erase(f);
  }

  // Compile, recording each include's name, includer and text hash (and, for
  // a failure, the includes not found).
  Entry entry;
  Resolved seen;
  bool refused = false;
  CompileOptions recording = options;
  recording.resolveInclude = [&](const std::string& name, const std::string& includer) {
    const uint32_t from = includerIndex(includer, source, seen);
    auto file = resolveInclude(options, name, includer, seen);
    if (file && !file->path.empty()) entry.includes.push_back({name, from, fnv1a64(file->text)});
    if (!file) entry.includes.push_back({name, from, 0, true});
    refused = refused || (file && file->path.empty());
    return file;
  };
  ++stats_.compilations;
  auto compiled = compileShader(source, recording);
  if (!compiled) {
    if (!refused) failures_[failureKey] = {std::move(entry.includes), compiled.error()};
    return compiled.error();
  }
  std::erase_if(entry.includes, [](const IncludeRecord& r) { return r.missing; });
  entry.spirv = compiled->spirv;
  entry.reflection = compiled->reflection;
  writeDisk(key, entry);
  memory_[key] = std::move(entry);
  return Compiled{std::move(*compiled), std::move(seen.stamps)};
}

// Whether the includes a failed compile recorded resolve as they did: the
// found ones to the same texts, the missing ones still to nothing.
bool ShaderCache::sameIncludes(const std::vector<IncludeRecord>& includes, const ShaderSource& source,
                               const CompileOptions& options) const {
  Resolved seen;
  for (const IncludeRecord& inc : includes) {
    if (inc.includer > seen.paths.size()) return false;
    const std::string& from = inc.includer == 0 ? source.path : seen.paths[inc.includer - 1];
    auto file = resolveInclude(options, inc.name, from, seen);
    if (inc.missing ? file.has_value() : (!file || file->path.empty() || fnv1a64(file->text) != inc.textHash))
      return false;
  }
  return true;
}

std::optional<ShaderCache::Entry> ShaderCache::readDisk(uint64_t key) const {
  if (diskDir_.empty()) return std::nullopt;
  auto bytes = readWholeFile(diskPath(key));
  if (!bytes) return std::nullopt;
  return decodeEntry(key, *bytes);
}

void ShaderCache::writeDisk(uint64_t key, const Entry& entry) const {
  if (diskDir_.empty()) return;
  std::error_code ec;
  fs::create_directories(diskDir_, ec);
  const fs::path target = diskPath(key);
  // A unique temporary name in the same folder, so the rename is atomic and
  // concurrent writers (other processes) never share one.
  fs::path temp = target;
  temp += ".tmp" + std::to_string(std::random_device{}());
  {
    std::ofstream out(temp, std::ios::binary | std::ios::trunc);
    const std::string bytes = encodeEntry(key, entry);
    out.write(bytes.data(), std::streamsize(bytes.size()));
    out.close();
    if (!out) {
      fs::remove(temp, ec);
      return;
    }
  }
  fs::rename(temp, target, ec);
  if (ec) fs::remove(temp, ec);
}

}  // namespace postfx
