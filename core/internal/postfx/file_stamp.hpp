// File stamps: how the registry notices that an effect file, a shader or an
// include changed on disk (mtime and size for a cheap first check, the
// content's FNV-1a-64 to decide), and the hash itself. Internal.
#pragma once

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
// mtime and size for a cheap first check, the FNV-1a-64 of the content to decide.
struct FileStamp {
  std::string path;
  std::filesystem::file_time_type mtime{};
  std::uintmax_t size = 0;
  uint64_t contentHash = 0;
};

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
// mtime and size are unchanged (one stat); otherwise the content is hashed,
// and if it is the same (a touch), `stamp` takes the new mtime/size.
bool fileUnchanged(FileStamp& stamp);

}  // namespace postfx
