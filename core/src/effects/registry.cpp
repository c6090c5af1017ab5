#include "postfx/registry.hpp"

#include "postfx/registry_internals.hpp"

#include "effects/path_confinement.hpp"

#include <fstream>
#include <sstream>

namespace postfx {
namespace fs = std::filesystem;

namespace {

Result<std::string> readText(const fs::path& path, SourceLocation from = {}) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return makeError(ErrorCode::FileNotFound, "cannot read '" + path.string() + "'", std::move(from));
  std::ostringstream text;
  text << in.rdbuf();
  return text.str();
}

// Whether `path` is a regular file. Never throws: a symlink loop, a
// permission error or a dangling link is "not there" (std::filesystem's
// throwing overloads would escape load() and available()).
bool isRegularFile(const fs::path& path) {
  std::error_code ec;
  return fs::is_regular_file(path, ec) && !ec;
}

// Refuses a file larger than `limit` before reading it (an absent file is
// left to the read that follows, which names it).
Status checkFileSize(const fs::path& path, uintmax_t limit, const std::string& what) {
  std::error_code ec;
  const uintmax_t size = fs::file_size(path, ec);
  if (!ec && size > limit)
    return makeError(ErrorCode::InvalidArgument, what + " '" + path.string() + "' has " + std::to_string(size) +
                                                     " bytes (at most " + std::to_string(limit) + ")");
  return okStatus();
}

bool looksLikePath(std::string_view s) {
  return s.find('/') != std::string_view::npos || s.find('.') != std::string_view::npos;
}

}  // namespace

Registry::Registry(std::span<const uint32_t> vertexSpirv, std::span<const uint32_t> positionOnlySpirv)
    : in_(std::make_unique<Internals>()) {
  in_->vertexSpirv = vertexSpirv;
  in_->positionOnlySpirv = positionOnlySpirv;
}
Registry::~Registry() = default;
Registry::Registry(Registry&&) noexcept = default;
Registry& Registry::operator=(Registry&&) noexcept = default;

void Registry::setDiskCache(fs::path dir) { in_->shaders.setDiskDirectory(std::move(dir)); }
const ShaderCacheStats& Registry::compileStats() const { return in_->shaders.stats(); }

void Registry::addBuiltin(BuiltinEffect effect) { builtins_.push_back(std::move(effect)); }

void Registry::addSearchPath(fs::path folder) { searchPath_.push_back(std::move(folder)); }

std::vector<EffectSummary> Registry::available() const {
  std::vector<EffectSummary> out;
  for (const auto& b : builtins_) {
    const std::string path = "<built-in>/" + std::string(b.name) + kEffectFileExtension;
    auto d = parseEffectDescription(path, std::string(b.descriptionJson));
    if (d.ok()) out.push_back({d->name, d->description, "built-in", d->params, {}});
  }
  const size_t builtinCount = out.size();
  for (const auto& folder : searchPath_) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec)) {
      const fs::path path = it->path();
      if (path.extension() != kEffectFileExtension) continue;
      const std::string stem = path.stem().string();
      EffectSummary summary{stem, {}, path.string(), {}, {}};
      if (!isRegularFile(path)) {
        summary.problem = "not a regular file (or a link that does not resolve)";
      } else if (auto text = readText(path); !text) {
        summary.problem = text.error().describe();
      } else if (auto d = parseEffectDescription(path.string(), *text); !d) {
        summary.problem = d.error().describe();
      } else {
        summary.name = d->name;
        summary.description = d->description;
        summary.params = d->params;
      }
      for (size_t i = 0; i < builtinCount; ++i)
        if (out[i].name == summary.name || out[i].name == stem)
          summary.problem = "shadowed: loading '" + out[i].name + "' by name gives the built-in; load this file by its path";
      out.push_back(std::move(summary));
    }
  }
  return out;
}

Result<std::shared_ptr<const EffectDefinition>> Registry::load(std::string_view nameOrPath) {
  const std::string request(nameOrPath);
  if (request.empty()) return makeError(ErrorCode::UnknownEffect, "empty effect name");
  if (looksLikePath(request)) {
    const fs::path path(request);
    if (path.extension() != kEffectFileExtension)
      return makeError(ErrorCode::WrongExtension, "'" + request + "' is not an effect file: expected the extension '" +
                                                      kEffectFileExtension + "', got '" +
                                                      path.extension().string() + "'");
    if (!isRegularFile(path))
      return makeError(ErrorCode::FileNotFound, "effect file '" + request + "' does not exist or is not a regular file");
    return loadFile(path);
  }
  for (const auto& b : builtins_)
    if (b.name == request) return loadBuiltin(b);
  for (const auto& folder : searchPath_) {
    const fs::path candidate = folder / (request + kEffectFileExtension);
    if (isRegularFile(candidate)) return loadFile(candidate);
    std::error_code ec;
    if (fs::symlink_status(candidate, ec).type() != fs::file_type::not_found && !ec)
      return makeError(ErrorCode::FileNotFound, "effect file '" + candidate.string() +
                                                    "' is not a regular file (a directory, device, or a link that does "
                                                    "not resolve: a loop or a missing target)");
  }
  // The thesis's check: a file of that name with another extension is refused.
  for (const auto& folder : searchPath_) {
    std::error_code ec;
    for (fs::directory_iterator it(folder, ec), end; !ec && it != end; it.increment(ec))
      if (it->path().stem() == request)
        return makeError(ErrorCode::WrongExtension,
                         "found '" + it->path().string() + "' but effect files must end in '" +
                             kEffectFileExtension + "'");
  }
  std::string names;
  for (const auto& s : available())
    if (s.problem.empty()) names += (names.empty() ? "" : ", ") + s.name;
  return makeError(ErrorCode::UnknownEffect, "no effect named '" + request + "' (available: " + names + ")");
}

Result<std::shared_ptr<const EffectDefinition>> Registry::loadBuiltin(const BuiltinEffect& b) {
  const std::string path = "<built-in>/" + std::string(b.name) + kEffectFileExtension;
  if (auto it = in_->cache.find(path); it != in_->cache.end()) return it->second.definition;
  auto desc = parseEffectDescription(path, std::string(b.descriptionJson));
  if (!desc) return desc.error();
  if (desc->passes.size() != b.passSpirv.size())
    return makeError(ErrorCode::InvalidArgument, "built-in '" + desc->name + "' was embedded with a different pass count");
  std::vector<CompiledShader> shaders;
  for (size_t p = 0; p < b.passSpirv.size(); ++p) {
    const auto& words = b.passSpirv[p];
    CompiledShader s;
    s.spirv.assign(words.begin(), words.end());
    if (p < b.passSource.size()) s.source = std::string(b.passSource[p]);
    s.dependencies.push_back("<built-in>/" + desc->passes[p].shader);
    auto r = reflectShader(s.spirv);
    if (!r) return r.error();
    s.reflection = std::move(*r);
    shaders.push_back(std::move(s));
  }
  auto def = linkEffect(std::move(*desc), std::move(shaders));
  if (def) in_->cache[path] = {*def, {}};
  return def;
}

// The cached definition if every file it was built from is unchanged, else a
// fresh one (which replaces it in the cache when it loads).
Result<std::shared_ptr<const EffectDefinition>> Registry::loadFile(const fs::path& path) {
  std::error_code ec;
  fs::path canonical = fs::weakly_canonical(path, ec);
  const std::string key = (ec ? path : canonical).string();
  if (auto it = in_->cache.find(key); it != in_->cache.end()) {
    bool unchanged = true;
    for (FileStamp& stamp : it->second.stamps) unchanged = unchanged && fileUnchanged(stamp);
    if (unchanged) return it->second.definition;
  }
  auto def = compileFile(path);
  if (def) in_->cache[key] = {*def, (*def)->stamps};
  return def;
}

// Reads, parses, compiles (through the shader cache) and links one effect
// file, stamping every file read before reading it.
Result<std::shared_ptr<const EffectDefinition>> Registry::compileFile(const fs::path& path) {
  POSTFX_TRY(checkFileSize(path, kMaxEffectFileBytes, "effect file"));
  auto file = readStamped(path);
  if (!file) return makeError(ErrorCode::FileNotFound, "cannot read '" + path.string() + "'");
  auto desc = parseEffectDescription(path.string(), file->text);
  if (!desc) return desc.error();
  std::vector<FileStamp> stamps{std::move(file->stamp)};
  auto addStamp = [&stamps](FileStamp s) {
    for (const FileStamp& have : stamps)
      if (have.path == s.path) return;
    stamps.push_back(std::move(s));
  };
  std::vector<CompiledShader> shaders;
  const std::vector<ParamComponents> defaults = defaultValues(*desc);
  const PathConfinement confinement = confinementFor(path, searchPath_, unconfinedPaths_);
  for (const PassDescription& pass : desc->passes) {
    const fs::path shaderPath = path.parent_path() / pass.shader;
    if (auto problem = confinementProblem(confinement, shaderPath, pass.shader))
      return makeError(ErrorCode::FileNotFound, "pass '" + pass.name + "': shader " + *problem, pass.where);
    POSTFX_TRY(checkFileSize(shaderPath, kMaxShaderFileBytes, "pass '" + pass.name + "': shader"));
    auto source = readStamped(shaderPath);
    if (!source)
      return makeError(ErrorCode::FileNotFound,
                       "pass '" + pass.name + "': shader '" + shaderPath.string() + "' does not exist", pass.where);
    addStamp(std::move(source->stamp));
    ShaderSource src{shaderPath.string(), std::move(source->text), pass.language, ShaderStage::Fragment, pass.entry};
    CompileOptions options;
    options.defines = passDefines(*desc, pass, defaults);
    options.includeGuard = [&confinement](const fs::path& candidate, const std::string& written) {
      return confinementProblem(confinement, candidate, written);
    };
    auto compiled = in_->shaders.compile(src, options);
    if (!compiled) return compiled.error();
    for (FileStamp& s : compiled->includeStamps) addStamp(std::move(s));
    shaders.push_back(std::move(compiled->shader));
  }
  auto def = linkEffect(std::move(*desc), std::move(shaders));
  if (!def) return def.error();
  auto withFile = std::make_shared<EffectDefinition>(**def);
  withFile->dependencies.insert(withFile->dependencies.begin(), path.string());
  withFile->stamps = std::move(stamps);
  return std::shared_ptr<const EffectDefinition>(std::move(withFile));
}

Result<std::optional<std::shared_ptr<const EffectDefinition>>> Registry::reloadIfChanged(
    const EffectDefinition& current) {
  using Reloaded = std::optional<std::shared_ptr<const EffectDefinition>>;
  if (current.stamps.empty()) return Reloaded{};  // a built-in (or not from a file)
  // Check against the registry's copy of the stamps when it still holds
  // `current` (so touches are remembered), else against the definition's.
  std::vector<FileStamp> local;
  std::vector<FileStamp>* stamps = nullptr;
  for (auto& [key, cached] : in_->cache)
    if (cached.definition.get() == &current) stamps = &cached.stamps;
  if (!stamps) stamps = &(local = current.stamps);
  bool unchanged = true;
  for (FileStamp& stamp : *stamps) unchanged = unchanged && fileUnchanged(stamp);
  if (unchanged) return Reloaded{};
  auto def = loadFile(current.desc.path);
  if (!def) return def.error();
  if (def->get() == &current) return Reloaded{};
  return Reloaded{std::move(*def)};
}

Result<CompiledShader> RegistryAccess::compileShader(Registry& registry, const ShaderSource& source,
                                                    const CompileOptions& options) {
  auto compiled = registry.in_->shaders.compile(source, options);
  if (!compiled) return compiled.error();
  return std::move(compiled->shader);
}

}  // namespace postfx
