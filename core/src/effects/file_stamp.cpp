// File stamps and FNV-1a-64 (file_stamp.hpp).
#include "postfx/file_stamp.hpp"

#include <fstream>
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
  s.mtime = fs::last_write_time(path, ec);
  if (ec) return std::nullopt;
  s.size = fs::file_size(path, ec);
  if (ec) return std::nullopt;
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
  if (now->mtime == stamp.mtime && now->size == stamp.size) return true;
  auto text = readWholeFile(stamp.path);
  if (!text || fnv1a64(*text) != stamp.contentHash) return false;
  stamp.mtime = now->mtime;  // a touch: remember, so the next check is one stat again
  stamp.size = now->size;
  return true;
}

}  // namespace postfx
