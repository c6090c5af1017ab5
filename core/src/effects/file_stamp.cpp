// File stamps and FNV-1a-64 (file_stamp.hpp).
#include "postfx/file_stamp.hpp"

#include <fstream>
#if __has_include(<sys/stat.h>)
#include <sys/stat.h>
#endif
#include <sstream>

namespace postfx {
namespace fs = std::filesystem;

uint64_t fnv1a64(std::string_view bytes, uint64_t seed) {
  uint64_t h = seed;
  for (unsigned char c : bytes) {
    h ^= c;
    h *= 0x100000001b3ull;
  }
  return h;
}

std::optional<std::string> readWholeFile(const fs::path& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::nullopt;
  std::ostringstream text;
  text << in.rdbuf();
  if (in.bad()) return std::nullopt;
  return text.str();
}

std::optional<FileStamp> statFile(const fs::path& path) {
  std::error_code ec;
  if (!fs::is_regular_file(path, ec)) return std::nullopt;
  FileStamp s;
  s.path = path.string();
  s.statTime = fs::file_time_type::clock::now();
  s.mtime = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  s.size = fs::file_size(path, ec);
  if (ec) return std::nullopt;
#if __has_include(<sys/stat.h>)
  struct stat st {};
  if (::stat(path.c_str(), &st) == 0) {
    s.changeTimeNs = int64_t(st.st_ctim.tv_sec) * 1000000000 + st.st_ctim.tv_nsec;
    s.inode = uint64_t(st.st_ino);
  }
#endif
  return s;
}

std::optional<StampedText> readStamped(const fs::path& path) {
  auto stamp = statFile(path);
  if (!stamp) return std::nullopt;
  auto text = readWholeFile(path);
  if (!text) return std::nullopt;
  stamp->contentHash = fnv1a64(*text);
  return StampedText{std::move(*stamp), std::move(*text)};
}

bool fileUnchanged(FileStamp& stamp) {
  auto now = statFile(stamp.path);
  if (!now) return false;
  const bool sameStat = now->mtime == stamp.mtime && now->size == stamp.size &&
                        now->changeTimeNs == stamp.changeTimeNs && now->inode == stamp.inode;
  const bool racy = stamp.mtime + kRacyWindow >= stamp.statTime;
  if (sameStat && !racy) return true;
  auto text = readWholeFile(stamp.path);
  if (!text || fnv1a64(*text) != stamp.contentHash) return false;
  // A touch, or a racy stamp confirmed: remember the stat, so once the window
  // has passed the next check is one stat again.
  const uint64_t hash = stamp.contentHash;
  stamp = *now;
  stamp.contentHash = hash;
  return true;
}

}  // namespace postfx
