// Transient render targets, pooled by description. A plan's targets are
// acquired from the pool when the plan is realised; targets no plan uses any
// more are destroyed by trim(), so removing an effect returns its memory.
#pragma once

#include <vector>

#include "plan/texture_desc.hpp"
#include "postfx/device.hpp"

namespace postfx {

class TargetPool {
 public:
  explicit TargetPool(Device& device) : device_(device) {}
  ~TargetPool();
  TargetPool(const TargetPool&) = delete;
  TargetPool& operator=(const TargetPool&) = delete;

  // Marks every pooled texture free (the previous plan no longer holds them).
  void releaseAll();
  // A free texture of exactly `desc`, or a new one.
  Result<TextureHandle> acquire(const TextureDesc& desc);
  // Destroys the free textures.
  void trim();
  // The textures acquire() created since the last commit() are kept
  // (commit) or destroyed again (rollback: a realisation that failed).
  void commit();
  void rollback();

  size_t textureCount() const { return entries_.size(); }
  uint64_t bytes() const;

 private:
  struct Entry {
    TextureDesc desc;
    TextureHandle texture;
    bool inUse = false;
    bool fresh = false;  // created since the last commit()
  };
  Device& device_;
  std::vector<Entry> entries_;
};

}  // namespace postfx
