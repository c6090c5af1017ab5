#include "run/target_pool.hpp"

namespace postfx {

TargetPool::~TargetPool() {
  for (auto& e : entries_) device_.destroyTexture(e.texture);
}

void TargetPool::releaseAll() {
  for (auto& e : entries_) e.inUse = false;
}

Result<TextureHandle> TargetPool::acquire(const TextureDesc& desc) {
  for (auto& e : entries_) {
    if (!e.inUse && sameDesc(e.desc, desc)) {
      e.inUse = true;
      return e.texture;
    }
  }
  auto t = device_.createTexture(desc);
  if (!t) return t.error();
  entries_.push_back({desc, *t, true, true});
  return *t;
}

void TargetPool::trim() {
  for (size_t i = 0; i < entries_.size();) {
    if (!entries_[i].inUse) {
      device_.destroyTexture(entries_[i].texture);
      entries_.erase(entries_.begin() + std::ptrdiff_t(i));
    } else {
      ++i;
    }
  }
}

void TargetPool::commit() {
  for (auto& e : entries_) e.fresh = false;
}

void TargetPool::rollback() {
  std::erase_if(entries_, [&](const Entry& e) {
    if (e.fresh) device_.destroyTexture(e.texture);
    return e.fresh;
  });
}

uint64_t TargetPool::bytes() const {
  uint64_t total = 0;
  for (const auto& e : entries_) total += textureBytes(e.desc);
  return total;
}

}  // namespace postfx
