// File stamps: how the registry notices that an effect file, a shader or an
// include changed on disk (mtime and size for a cheap first check, the
// content's FNV-1a-64 to decide), and the hash itself. Internal.
#pragma once

#include <chrono>
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace postfx {

inline constexpr uint64_t kFnv1a64Offset = 0xcbf29ce484222325ull;
// FNV-1a, 64 bits. Not cryptographic: detects edits and corruption, not attacks.
uint64_t fnv1a64(std::string_view bytes, uint64_t seed = kFnv1a64Offset);

// A file as it was when an effect was loaded from it (Registry::reloadIfChanged):
// mtime, size, status-change time and inode for a cheap first check, the
// FNV-1a-64 of the content to decide.
struct FileStamp {
  std::string path;
  std::filesystem::file_time_type mtime{};
  std::uintmax_t size = 0;
  // POSIX st_ctim (ns) and st_ino: an edit whose mtime is put back (touch -r,
  // cp -p, tar) or a file replaced by a rename still changes these. 0 where
  // the platform has no stat().
  int64_t changeTimeNs = 0;
  uint64_t inode = 0;
  uint64_t contentHash = 0;
  // When the stat was taken. A file modified within kRacyWindow before it is
  // "racy": a second edit in the same timestamp tick keeps mtime and size
  // (and ctime on coarse file systems), so it is checked by content until
  // the window has passed (as git does for racily clean index entries).
  std::filesystem::file_time_type statTime{};
};
inline constexpr std::chrono::seconds kRacyWindow{2};

// The file's bytes; nullopt when it cannot be read.
std::optional<std::string> readWholeFile(const std::filesystem::path& path);

// File size and mtime, without reading (contentHash left 0). nullopt: not a
// readable regular file.
std::optional<FileStamp> statFile(const std::filesystem::path& path);

// Stat, then read (in that order, so an edit racing the read leaves a stamp
// older than the content and is noticed next time). nullopt: unreadable.
struct StampedText {
  FileStamp stamp;
  std::string text;
};
std::optional<StampedText> readStamped(const std::filesystem::path& path);

// True if the file still has the content `stamp` recorded. Cheap when its
// stat is unchanged and not racy (one stat); otherwise the content is
// hashed, and if it is the same (a touch), `stamp` takes the new stat.
bool fileUnchanged(FileStamp& stamp);

}  // namespace postfx
