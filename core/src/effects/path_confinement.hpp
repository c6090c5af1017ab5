// Where an effect file may read its shaders and includes from: under its own
// folder or one of the registry's search paths, as regular files, after
// following every link. An untrusted effect file cannot make postfx read
// /etc/passwd, a device or a FIFO, or escape with ".." or a symlink.
#pragma once

#include <filesystem>
#include <optional>
#include <string>
#include <vector>

namespace postfx {

struct PathConfinement {
  std::vector<std::filesystem::path> roots;  // canonical folders
  bool unconfined = false;                   // the host opted out: any path
};

// The roots for an effect file: its own folder and every search path.
PathConfinement confinementFor(const std::filesystem::path& effectFile,
                               const std::vector<std::filesystem::path>& searchPaths, bool unconfined);

// Why `candidate` (a path an effect file names, as written: `written`) may not
// be read, or nullopt when it may. A path that does not exist is allowed here
// (the read that follows reports it, or an include falls back to the built-in
// headers); an absolute path is refused even then.
std::optional<std::string> confinementProblem(const PathConfinement& c, const std::filesystem::path& candidate,
                                              const std::string& written);

}  // namespace postfx
