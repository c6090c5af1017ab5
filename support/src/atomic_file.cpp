#include "atomic_file.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <atomic>
#include <cerrno>
#include <cstring>
#include <filesystem>

namespace postfx::support::detail {
namespace {

namespace fs = std::filesystem;

Error writeError(const std::string& path, const char* what, int err) {
  return makeError(ErrorCode::InvalidArgument,
                   "cannot write '" + path + "': " + what + ": " + std::strerror(err));
}

// Writes all of `bytes` to `fd`, retrying short writes and EINTR; errno on failure.
int writeAll(int fd, std::span<const uint8_t> bytes) {
  size_t done = 0;
  while (done < bytes.size()) {
    const ssize_t n = ::write(fd, bytes.data() + done, bytes.size() - done);
    if (n < 0 && errno == EINTR) continue;
    if (n <= 0) return n < 0 ? errno : EIO;
    done += size_t(n);
  }
  return 0;
}

// `path` as the caller gave it (for messages), `target` what it resolves to.
Status writeInPlace(const std::string& path, const fs::path& target, std::span<const uint8_t> bytes) {
  const int fd = ::open(target.c_str(), O_WRONLY | O_CLOEXEC);
  if (fd < 0) return writeError(path, "open", errno);
  if (const int err = writeAll(fd, bytes)) {
    ::close(fd);
    return writeError(path, "write", err);
  }
  if (::close(fd) != 0) return writeError(path, "close", errno);
  return okStatus();
}

}  // namespace

Status writeFileAtomically(const std::string& path, std::span<const uint8_t> bytes) {
  std::error_code ec;
  fs::path target = path;
  if (fs::is_symlink(target, ec)) {
    target = fs::weakly_canonical(target, ec);
    if (ec) return writeError(path, "resolving the link", ec.value());
  }
  const fs::file_status st = fs::status(target, ec);
  if (fs::exists(st) && !fs::is_regular_file(st)) {
    if (fs::is_directory(st)) return makeError(ErrorCode::InvalidArgument, "cannot write '" + path + "': it is a folder");
    return writeInPlace(path, target, bytes);
  }
  // Same folder, so the rename cannot cross file systems; the name is unique
  // per process and call, O_EXCL refuses to reuse anything already there.
  static std::atomic<unsigned> counter{0};
  const fs::path temp = target.parent_path() / ("." + target.filename().string() + ".tmp-" +
                                                std::to_string(::getpid()) + "-" + std::to_string(counter++));
  const int fd = ::open(temp.c_str(), O_WRONLY | O_CREAT | O_EXCL | O_CLOEXEC, 0666);
  if (fd < 0) return writeError(path, "creating a temporary file in its folder", errno);
  int err = writeAll(fd, bytes);
  const char* step = "write";
  if (!err && ::fsync(fd) != 0) err = errno, step = "flush";
  if (::close(fd) != 0 && !err) err = errno, step = "close";
  if (!err && ::rename(temp.c_str(), target.c_str()) != 0) err = errno, step = "rename";
  if (err) {
    ::unlink(temp.c_str());
    return writeError(path, step, err);
  }
  return okStatus();
}

}  // namespace postfx::support::detail
