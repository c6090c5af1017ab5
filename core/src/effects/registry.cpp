#include "postfx/registry.hpp"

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

bool looksLikePath(std::string_view s) {
  return s.find('/') != std::string_view::npos || s.find('.') != std::string_view::npos;
}

}  // namespace

Registry::Registry(std::span<const uint32_t> vertexSpirv, std::span<const uint32_t> positionOnlySpirv)
    : vertexSpirv_(vertexSpirv), positionOnlySpirv_(positionOnlySpirv) {}

void Registry::addBuiltin(BuiltinEffect effect) { builtins_.push_back(std::move(effect)); }

void Registry::addSearchPath(fs::path folder) { searchPath_.push_back(std::move(folder)); }

std::vector<EffectSummary> Registry::available() const {
  std::vector<EffectSummary> out;
  for (const auto& b : builtins_) {
    const std::string path = "<built-in>/" + std::string(b.name) + kEffectFileExtension;
    auto d = parseEffectDescription(path, std::string(b.descriptionJson));
    if (d.ok()) out.push_back({d->name, d->description, "built-in", d->params});
  }
  for (const auto& folder : searchPath_) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec)) {
      if (entry.path().extension() != kEffectFileExtension) continue;
      auto text = readText(entry.path());
      if (!text) continue;
      auto d = parseEffectDescription(entry.path().string(), *text);
      if (d.ok()) out.push_back({d->name, d->description, entry.path().string(), d->params});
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
    if (!fs::exists(path)) return makeError(ErrorCode::FileNotFound, "effect file '" + request + "' does not exist");
    return loadFile(path);
  }
  for (const auto& b : builtins_)
    if (b.name == request) return loadBuiltin(b);
  for (const auto& folder : searchPath_) {
    const fs::path candidate = folder / (request + kEffectFileExtension);
    if (fs::exists(candidate)) return loadFile(candidate);
  }
  // The thesis's check: a file of that name with another extension is refused.
  for (const auto& folder : searchPath_) {
    std::error_code ec;
    for (const auto& entry : fs::directory_iterator(folder, ec))
      if (entry.path().stem() == request)
        return makeError(ErrorCode::WrongExtension,
                         "found '" + entry.path().string() + "' but effect files must end in '" +
                             kEffectFileExtension + "'");
  }
  std::string names;
  for (const auto& s : available()) names += (names.empty() ? "" : ", ") + s.name;
  return makeError(ErrorCode::UnknownEffect, "no effect named '" + request + "' (available: " + names + ")");
}

Result<std::shared_ptr<const EffectDefinition>> Registry::loadBuiltin(const BuiltinEffect& b) {
  const std::string path = "<built-in>/" + std::string(b.name) + kEffectFileExtension;
  if (auto it = cache_.find(path); it != cache_.end()) return it->second.definition;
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
  if (def) cache_[path] = {*def, {}};
  return def;
}

// The cached definition if every file it was built from is unchanged, else a
// fresh one (which replaces it in the cache when it loads).
Result<std::shared_ptr<const EffectDefinition>> Registry::loadFile(const fs::path& path) {
  const std::string key = fs::weakly_canonical(path).string();
  if (auto it = cache_.find(key); it != cache_.end()) {
    bool unchanged = true;
    for (FileStamp& stamp : it->second.stamps) unchanged = unchanged && fileUnchanged(stamp);
    if (unchanged) return it->second.definition;
  }
  auto def = compileFile(path);
  if (def) cache_[key] = {*def, (*def)->stamps};
  return def;
}

// Reads, parses, compiles (through the shader cache) and links one effect
// file, stamping every file read before reading it.
Result<std::shared_ptr<const EffectDefinition>> Registry::compileFile(const fs::path& path) {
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
  for (const PassDescription& pass : desc->passes) {
    const fs::path shaderPath = path.parent_path() / pass.shader;
    auto source = readStamped(shaderPath);
    if (!source)
      return makeError(ErrorCode::FileNotFound,
                       "pass '" + pass.name + "': shader '" + shaderPath.string() + "' does not exist", pass.where);
    addStamp(std::move(source->stamp));
    ShaderSource src{shaderPath.string(), std::move(source->text), pass.language, ShaderStage::Fragment, pass.entry};
    CompileOptions options;
    options.defines = passDefines(*desc, pass, defaults);
    auto compiled = shaders_.compile(src, options);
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
  for (auto& [key, cached] : cache_)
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

Result<CompiledShader> Registry::compileShader(const ShaderSource& source, const CompileOptions& options) {
  auto compiled = shaders_.compile(source, options);
  if (!compiled) return compiled.error();
  return std::move(compiled->shader);
}

}  // namespace postfx
