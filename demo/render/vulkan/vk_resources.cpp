#include "render/vulkan/vk_resources.hpp"

#include <cstring>
#include <string>
#include <utility>

namespace postfx::demo::vk {

Result<Buffer> Buffer::create(Context& ctx, VkDeviceSize size, VkBufferUsageFlags usage, bool hostVisible,
                              const char* what) {
  Buffer b;
  b.device_ = ctx.device;
  b.size_ = size;
  VkBufferCreateInfo bc{VK_STRUCTURE_TYPE_BUFFER_CREATE_INFO};
  bc.size = size;
  bc.usage = usage;
  bc.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  DEMO_VK_CHECK(vkCreateBuffer(ctx.device, &bc, nullptr, &b.buffer_), what);
  VkMemoryRequirements req;
  vkGetBufferMemoryRequirements(ctx.device, b.buffer_, &req);
  const VkMemoryPropertyFlags wanted = hostVisible
                                           ? VK_MEMORY_PROPERTY_HOST_VISIBLE_BIT | VK_MEMORY_PROPERTY_HOST_COHERENT_BIT
                                           : VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT;
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, wanted);
  if (ai.memoryTypeIndex == UINT32_MAX && !hostVisible) ai.memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, 0);
  if (ai.memoryTypeIndex == UINT32_MAX) {
    return makeError(ErrorCode::Unsupported, std::string("vulkan backend: no memory type for ") + what);
  }
  DEMO_VK_CHECK(vkAllocateMemory(ctx.device, &ai, nullptr, &b.memory_), what);
  DEMO_VK_CHECK(vkBindBufferMemory(ctx.device, b.buffer_, b.memory_, 0), what);
  if (hostVisible) DEMO_VK_CHECK(vkMapMemory(ctx.device, b.memory_, 0, VK_WHOLE_SIZE, 0, &b.mapped_), what);
  return b;
}

Result<Buffer> Buffer::upload(Context& ctx, std::span<const uint8_t> bytes, VkBufferUsageFlags usage,
                              const char* what) {
  const VkDeviceSize size = bytes.empty() ? 4 : bytes.size();
  auto staging = create(ctx, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, what);
  if (!staging) return staging.error();
  if (!bytes.empty()) std::memcpy(staging->data(), bytes.data(), bytes.size());
  auto b = create(ctx, size, usage | VK_BUFFER_USAGE_TRANSFER_DST_BIT, false, what);
  if (!b) return b.error();
  POSTFX_TRY(ctx.oneShot(what, [&](VkCommandBuffer cmd) {
    VkBufferCopy region{0, 0, size};
    vkCmdCopyBuffer(cmd, staging->handle(), b->handle(), 1, &region);
    // The one-shot's fence wait orders this before any later submission's reads.
  }));
  return std::move(*b);
}

Buffer& Buffer::operator=(Buffer&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    buffer_ = std::exchange(o.buffer_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    mapped_ = std::exchange(o.mapped_, nullptr);
    size_ = std::exchange(o.size_, 0);
  }
  return *this;
}

void Buffer::reset() {
  if (buffer_) vkDestroyBuffer(device_, buffer_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);  // unmaps
  buffer_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
  mapped_ = nullptr;
  size_ = 0;
}

Result<Image> Image::create(Context& ctx, uint32_t width, uint32_t height, VkFormat format, VkImageUsageFlags usage,
                            VkImageAspectFlags aspect, const char* what) {
  Image img;
  img.device_ = ctx.device;
  img.format_ = format;
  img.width_ = width;
  img.height_ = height;
  VkImageCreateInfo ic{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ic.imageType = VK_IMAGE_TYPE_2D;
  ic.format = format;
  ic.extent = {width, height, 1};
  ic.mipLevels = 1;
  ic.arrayLayers = 1;
  ic.samples = VK_SAMPLE_COUNT_1_BIT;
  ic.tiling = VK_IMAGE_TILING_OPTIMAL;
  ic.usage = usage;
  ic.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ic.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  DEMO_VK_CHECK(vkCreateImage(ctx.device, &ic, nullptr, &img.image_), what);
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(ctx.device, img.image_, &req);
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT);
  if (ai.memoryTypeIndex == UINT32_MAX) ai.memoryTypeIndex = ctx.memoryType(req.memoryTypeBits, 0);
  if (ai.memoryTypeIndex == UINT32_MAX) {
    return makeError(ErrorCode::Unsupported, std::string("vulkan backend: no memory type for ") + what);
  }
  DEMO_VK_CHECK(vkAllocateMemory(ctx.device, &ai, nullptr, &img.memory_), what);
  DEMO_VK_CHECK(vkBindImageMemory(ctx.device, img.image_, img.memory_, 0), what);
  VkImageViewCreateInfo vc{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vc.image = img.image_;
  vc.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vc.format = format;
  vc.subresourceRange = {aspect, 0, 1, 0, 1};
  DEMO_VK_CHECK(vkCreateImageView(ctx.device, &vc, nullptr, &img.view_), what);
  return img;
}

Image& Image::operator=(Image&& o) noexcept {
  if (this != &o) {
    reset();
    device_ = std::exchange(o.device_, VK_NULL_HANDLE);
    image_ = std::exchange(o.image_, VK_NULL_HANDLE);
    memory_ = std::exchange(o.memory_, VK_NULL_HANDLE);
    view_ = std::exchange(o.view_, VK_NULL_HANDLE);
    format_ = std::exchange(o.format_, VK_FORMAT_UNDEFINED);
    width_ = std::exchange(o.width_, 0);
    height_ = std::exchange(o.height_, 0);
  }
  return *this;
}

void Image::reset() {
  if (view_) vkDestroyImageView(device_, view_, nullptr);
  if (image_) vkDestroyImage(device_, image_, nullptr);
  if (memory_) vkFreeMemory(device_, memory_, nullptr);
  view_ = VK_NULL_HANDLE;
  image_ = VK_NULL_HANDLE;
  memory_ = VK_NULL_HANDLE;
}

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageAspectFlags aspect, VkImageLayout from,
                  VkImageLayout to, VkAccessFlags srcAccess, VkAccessFlags dstAccess, VkPipelineStageFlags srcStage,
                  VkPipelineStageFlags dstStage) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {aspect, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, srcStage, dstStage, 0, 0, nullptr, 0, nullptr, 1, &b);
}

Status uploadImage(Context& ctx, const Image& image, std::span<const uint8_t> bytes, const char* what) {
  auto staging = Buffer::create(ctx, bytes.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, what);
  if (!staging) return staging.error();
  std::memcpy(staging->data(), bytes.data(), bytes.size());
  return ctx.oneShot(what, [&](VkCommandBuffer cmd) {
    imageBarrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED,
                 VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
                 VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
    VkBufferImageCopy region{};
    region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
    region.imageExtent = {image.width(), image.height(), 1};
    vkCmdCopyBufferToImage(cmd, staging->handle(), image.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
    imageBarrier(cmd, image.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                 VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
                 VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  });
}

}  // namespace postfx::demo::vk
