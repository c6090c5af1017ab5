#include "effects/path_confinement.hpp"

namespace postfx {
namespace fs = std::filesystem;

namespace {

// Canonical form that never throws (a loop or a permission error: the input).
fs::path canonicalOrSelf(const fs::path& p) {
  std::error_code ec;
  fs::path c = fs::weakly_canonical(fs::absolute(p, ec), ec);
  return ec ? p.lexically_normal() : c;
}

bool isUnder(const fs::path& path, const fs::path& root) {
  auto p = path.begin();
  for (auto r = root.begin(); r != root.end(); ++r, ++p) {
    if (r->empty()) continue;  // a trailing separator
    if (p == path.end() || *p != *r) return false;
  }
  return true;
}

}  // namespace

PathConfinement confinementFor(const fs::path& effectFile, const std::vector<fs::path>& searchPaths, bool unconfined) {
  PathConfinement c;
  c.unconfined = unconfined;
  c.roots.push_back(canonicalOrSelf(effectFile.parent_path().empty() ? fs::path(".") : effectFile.parent_path()));
  for (const fs::path& s : searchPaths) c.roots.push_back(canonicalOrSelf(s));
  return c;
}

std::optional<std::string> confinementProblem(const PathConfinement& c, const fs::path& candidate,
                                              const std::string& written) {
  if (c.unconfined) return std::nullopt;
  if (fs::path(written).is_absolute())
    return "'" + written + "' is an absolute path: effect files name files relative to their own folder";
  std::error_code ec;
  const fs::file_status linkStatus = fs::symlink_status(candidate, ec);
  if (ec || linkStatus.type() == fs::file_type::not_found) return std::nullopt;
  const fs::path real = canonicalOrSelf(candidate);
  bool inside = false;
  for (const fs::path& root : c.roots) inside = inside || isUnder(real, root);
  if (!inside)
    return "'" + written + "' resolves to '" + real.string() +
           "', outside the effect's folder and the registry's search paths";
  const fs::file_status status = fs::status(candidate, ec);
  if (ec || status.type() != fs::file_type::regular)
    return "'" + written + "' is not a regular file (a directory, device, FIFO or a link that does not resolve)";
  return std::nullopt;
}

}  // namespace postfx
