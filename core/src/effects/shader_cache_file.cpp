// The .pfxspv file format of ShaderCache (shader_cache.hpp): host byte order,
//   "PFXSPV\r\n"  u32 format version  u64 key
//   u32 n, n × { str name, u32 includer, u64 text hash }           includes
//   u32 uniformBytes, u32 n, n × { str name, u8 type, u32 offset, u32 size, u8 matrix rows contiguous },
//   u32 textureSlots, u32 n, n × str textureName, u8 readsTexcoord  reflection
//   u32 n, n × u32 SPIR-V word
//   u64 FNV-1a-64 of every byte before it
// where str = u32 length + bytes. Decoding checks the checksum first and every
// length against what is left, so no input can make it read out of bounds or
// allocate more than the file's size.
#include <cstring>

#include "postfx/shader_cache.hpp"

namespace postfx {
namespace {

constexpr char kMagic[8] = {'P', 'F', 'X', 'S', 'P', 'V', '\r', '\n'};
constexpr uint32_t kFormatVersion = 2;  // 2: float4x4 members and their layout byte
constexpr uint32_t kSpirvMagic = 0x07230203;

class Writer {
 public:
  void raw(const void* p, size_t n) { out_.append(static_cast<const char*>(p), n); }
  void u8(uint8_t v) { raw(&v, 1); }
  void u32(uint32_t v) { raw(&v, 4); }
  void u64(uint64_t v) { raw(&v, 8); }
  void str(const std::string& s) {
    u32(uint32_t(s.size()));
    raw(s.data(), s.size());
  }
  std::string take() { return std::move(out_); }
  const std::string& bytes() const { return out_; }

 private:
  std::string out_;
};

// Reads until the first failure; after that every read yields 0/"" and ok() is false.
class Reader {
 public:
  explicit Reader(std::string_view in) : in_(in) {}
  bool ok() const { return ok_; }
  bool atEnd() const { return pos_ == in_.size(); }
  bool raw(void* p, size_t n) {
    if (!ok_ || in_.size() - pos_ < n) return ok_ = false;
    std::memcpy(p, in_.data() + pos_, n);
    pos_ += n;
    return true;
  }
  uint8_t u8() { uint8_t v = 0; raw(&v, 1); return v; }
  uint32_t u32() { uint32_t v = 0; raw(&v, 4); return v; }
  uint64_t u64() { uint64_t v = 0; raw(&v, 8); return v; }
  std::string str() {
    const uint32_t n = u32();
    if (!ok_ || in_.size() - pos_ < n) { ok_ = false; return {}; }
    std::string s(in_.substr(pos_, n));
    pos_ += n;
    return s;
  }
  // A count of items at least `minBytes` each: refused if they cannot fit.
  uint32_t count(size_t minBytes) {
    const uint32_t n = u32();
    if (ok_ && size_t(n) * minBytes > in_.size() - pos_) ok_ = false;
    return ok_ ? n : 0;
  }

 private:
  std::string_view in_;
  size_t pos_ = 0;
  bool ok_ = true;
};

}  // namespace

std::string ShaderCache::encodeEntry(uint64_t key, const Entry& e) {
  Writer w;
  w.raw(kMagic, sizeof kMagic);
  w.u32(kFormatVersion);
  w.u64(key);
  w.u32(uint32_t(e.includes.size()));
  for (const IncludeRecord& inc : e.includes) {
    w.str(inc.name);
    w.u32(inc.includer);
    w.u64(inc.textHash);
  }
  const ShaderReflection& r = e.reflection;
  w.u32(r.uniformBytes);
  w.u32(uint32_t(r.uniforms.size()));
  for (const UniformMember& m : r.uniforms) {
    w.str(m.name);
    w.u8(uint8_t(m.type));
    w.u32(m.offset);
    w.u32(m.size);
    w.u8(m.matrixRowsContiguous ? 1 : 0);
  }
  w.u32(r.textureSlots);
  w.u32(uint32_t(r.textureNames.size()));
  for (const std::string& name : r.textureNames) w.str(name);
  w.u8(r.readsTexcoord ? 1 : 0);
  w.u32(uint32_t(e.spirv.size()));
  w.raw(e.spirv.data(), e.spirv.size() * sizeof(uint32_t));
  w.u64(fnv1a64(w.bytes()));
  return w.take();
}

std::optional<ShaderCache::Entry> ShaderCache::decodeEntry(uint64_t key, std::string_view bytes) {
  if (bytes.size() < sizeof kMagic + 4 + 8 + 8) return std::nullopt;
  const std::string_view body = bytes.substr(0, bytes.size() - 8);
  uint64_t checksum = 0;
  std::memcpy(&checksum, bytes.data() + body.size(), 8);
  if (fnv1a64(body) != checksum) return std::nullopt;

  Reader in(body);
  char magic[sizeof kMagic] = {};
  in.raw(magic, sizeof magic);
  if (std::memcmp(magic, kMagic, sizeof kMagic) != 0 || in.u32() != kFormatVersion || in.u64() != key)
    return std::nullopt;
  Entry e;
  for (uint32_t i = 0, n = in.count(16); i < n && in.ok(); ++i) {
    IncludeRecord inc;
    inc.name = in.str();
    inc.includer = in.u32();
    inc.textHash = in.u64();
    if (inc.includer > i) return std::nullopt;  // only the main source or an earlier include
    e.includes.push_back(std::move(inc));
  }
  ShaderReflection& r = e.reflection;
  r.uniformBytes = in.u32();
  for (uint32_t i = 0, n = in.count(14); i < n && in.ok(); ++i) {
    UniformMember m;
    m.name = in.str();
    const uint8_t type = in.u8();
    if (type > uint8_t(UniformType::Other)) return std::nullopt;
    m.type = UniformType(type);
    m.offset = in.u32();
    m.size = in.u32();
    m.matrixRowsContiguous = in.u8() != 0;
    r.uniforms.push_back(std::move(m));
  }
  r.textureSlots = in.u32();
  for (uint32_t i = 0, n = in.count(4); i < n && in.ok(); ++i) r.textureNames.push_back(in.str());
  r.readsTexcoord = in.u8() != 0;
  const uint32_t words = in.count(4);
  e.spirv.resize(words);
  in.raw(e.spirv.data(), size_t(words) * 4);
  if (!in.ok() || !in.atEnd() || e.spirv.empty() || e.spirv[0] != kSpirvMagic) return std::nullopt;
  return e;
}

}  // namespace postfx
