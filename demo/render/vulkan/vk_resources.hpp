// Buffers and images the demo owns (one dedicated allocation each: the demo
// creates few of them, all at scene load or on a size / buffer-set change).
// Both are move-only and destroy their objects with them; the owner makes
// sure the GPU no longer uses them (the demo waits for every frame).
#pragma once

#include <vulkan/vulkan.h>

#include <cstdint>
#include <span>

#include "postfx/error.hpp"
#include "render/vulkan/vk_context.hpp"

namespace postfx::demo::vk {

class Buffer {
 public:
  Buffer() = default;
  // hostVisible: HOST_VISIBLE | HOST_COHERENT and persistently mapped (data()),
  // else DEVICE_LOCAL.
  static Result<Buffer> create(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                               const char* what);
  // A device-local buffer filled with `bytes` through a staging buffer.
  static Result<Buffer> upload(Context& ctx, std::span<const uint8_t> bytes, VkBufferUsageFlags usage,
                               const char* what);
  ~Buffer() { reset(); }
  Buffer(Buffer&& o) noexcept { *this = std::move(o); }
  Buffer& operator=(Buffer&& o) noexcept;
  void reset();

  VkBuffer handle() const { return buffer_; }
  VkDeviceSize size() const { return size_; }
  uint8_t* data() const { return static_cast<uint8_t*>(mapped_); }  // host-visible only

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkBuffer buffer_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  void* mapped_ = nullptr;
  VkDeviceSize size_ = 0;
};

class Image {
 public:
  Image() = default;
  // 2D, one mip, one layer, optimal tiling, device-local, with a view of
  // `aspect`. Layout UNDEFINED until the caller transitions it.
  static Result<Image> create(Context& ctx, uint32_t width, uint32_t height, VkFormat format,
                              VkImageUsageFlags usage, VkImageAspectFlags aspect, const char* what);
  ~Image() { reset(); }
  Image(Image&& o) noexcept { *this = std::move(o); }
  Image& operator=(Image&& o) noexcept;
  void reset();
  explicit operator bool() const { return image_ != VK_NULL_HANDLE; }

  VkImage handle() const { return image_; }
  VkImageView view() const { return view_; }
  VkFormat format() const { return format_; }
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }

 private:
  VkDevice device_ = VK_NULL_HANDLE;
  VkImage image_ = VK_NULL_HANDLE;
  VkDeviceMemory memory_ = VK_NULL_HANDLE;
  VkImageView view_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  uint32_t width_ = 0, height_ = 0;
};

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                  VkPipelineStageFlags dstStage);

// Fills a colour image (any layout's contents discarded) with tightly packed
// `bytes` and leaves it in SHADER_READ_ONLY_OPTIMAL; waits.
Status uploadImage(Context& ctx, const Image& image, std::span<const uint8_t> bytes, const char* what);

}  // namespace postfx::demo::vk
