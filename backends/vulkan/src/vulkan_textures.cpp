// Textures: creation (optimal tiling, device-local, UNDEFINED ->
// SHADER_READ_ONLY_OPTIMAL at creation), import of host images, destruction
// (deferred while recorded work may use them), upload through the staging
// buffer, download through the readback buffer, and the framebuffer cache.
#include <cstring>
#include <string>

#include "postfx/vulkan/vulkan_device.hpp"
#include "vulkan_result.hpp"
#include "vulkan_state.hpp"

namespace postfx::vulkan {
namespace detail {
namespace {

// Every stage a postfx texture is touched in. Barriers out of
// SHADER_READ_ONLY_OPTIMAL wait for all of them; barriers into it make writes
// visible to sampling (the render pass's dependency and the next transfer
// barrier cover later attachment and transfer accesses).
constexpr VkPipelineStageFlags kUseStages = VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT |
                                            VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT |
                                            VK_PIPELINE_STAGE_TRANSFER_BIT;
// Earlier writes were already made available by the barrier or render-pass
// dependency that followed them, so barriers out of SHADER_READ_ONLY_OPTIMAL
// need only the execution dependency.
constexpr VkAccessFlags kNoAccess = 0;
constexpr VkAccessFlags kReadAccess = VK_ACCESS_SHADER_READ_BIT;

void imageBarrier(VkCommandBuffer cmd, VkImage image, VkImageLayout from, VkImageLayout to,
                  VkPipelineStageFlags srcStages, VkAccessFlags srcAccess,
                  VkPipelineStageFlags dstStages, VkAccessFlags dstAccess,
                  const VkBufferMemoryBarrier* bufferBarrier = nullptr) {
  VkImageMemoryBarrier b{VK_STRUCTURE_TYPE_IMAGE_MEMORY_BARRIER};
  b.srcAccessMask = srcAccess;
  b.dstAccessMask = dstAccess;
  b.oldLayout = from;
  b.newLayout = to;
  b.srcQueueFamilyIndex = b.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  b.image = image;
  b.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdPipelineBarrier(cmd, srcStages, dstStages, 0, 0, nullptr, bufferBarrier != nullptr ? 1 : 0,
                       bufferBarrier, 1, &b);
}

VkBufferImageCopy wholeImage(const TextureDesc& d) {
  VkBufferImageCopy c{};
  c.bufferOffset = 0;
  c.bufferRowLength = 0;    // tightly packed
  c.bufferImageHeight = 0;  // row 0 = y 0, top row first, no flip
  c.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  c.imageExtent = {d.width, d.height, 1};
  return c;
}

std::string textureName(TextureHandle h) { return "texture #" + std::to_string(h.id); }

Status createView(State& s, TextureRec& t, std::string_view what) {
  VkImageViewCreateInfo vi{VK_STRUCTURE_TYPE_IMAGE_VIEW_CREATE_INFO};
  vi.image = t.image;
  vi.viewType = VK_IMAGE_VIEW_TYPE_2D;
  vi.format = t.vkFormat;
  vi.subresourceRange = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  if (VkResult r = vkCreateImageView(s.device, &vi, s.allocator, &t.view); r != VK_SUCCESS) {
    t.view = VK_NULL_HANDLE;
    return vkFailure("vkCreateImageView", what, r);
  }
  return okStatus();
}

Status checkSize(State& s, uint32_t w, uint32_t h, const char* caller) {
  if (w >= 1 && h >= 1 && w <= s.info.maxTextureSize && h <= s.info.maxTextureSize) return okStatus();
  return makeError(ErrorCode::InvalidArgument,
                   std::string(caller) + ": size " + std::to_string(w) + "x" + std::to_string(h) +
                       " is outside 1.." + std::to_string(s.info.maxTextureSize) + " on this device");
}

// Grows `b` to at least `size` bytes; only done when nothing recorded uses it.
Status ensureHostBuffer(State& s, HostBuffer& b, VkDeviceSize size, VkBufferUsageFlags usage,
                        bool allowNonCoherent, const char* what) {
  if (b.buffer != VK_NULL_HANDLE && b.size >= size) return okStatus();
  destroyHostBuffer(s.device, s.allocator, b);
  auto nb = createHostBuffer(s.device, s.allocator, s.memProps, size, usage, allowNonCoherent, what);
  if (!nb) return nb.error();
  b = *nb;
  return okStatus();
}

}  // namespace

const TextureRec* State::findTexture(TextureHandle h) const {
  auto it = textures.find(h.id);
  return it == textures.end() ? nullptr : &it->second;
}

Status State::ensureFramebuffer(TextureRec& t, VkRenderPass pass) {
  if (t.framebuffer != VK_NULL_HANDLE && t.framebufferPass == pass) return okStatus();
  if (t.framebuffer != VK_NULL_HANDLE) {
    Garbage g;
    g.framebuffer = t.framebuffer;
    retire(g);
    t.framebuffer = VK_NULL_HANDLE;
  }
  VkFramebufferCreateInfo fi{VK_STRUCTURE_TYPE_FRAMEBUFFER_CREATE_INFO};
  fi.renderPass = pass;
  fi.attachmentCount = 1;
  fi.pAttachments = &t.view;
  fi.width = t.desc.width;
  fi.height = t.desc.height;
  fi.layers = 1;
  if (VkResult r = vkCreateFramebuffer(device, &fi, allocator, &t.framebuffer); r != VK_SUCCESS) {
    t.framebuffer = VK_NULL_HANDLE;
    return vkFailure("vkCreateFramebuffer", "draw target", r);
  }
  t.framebufferPass = pass;
  return okStatus();
}

}  // namespace detail

using detail::Garbage;
using detail::TextureRec;

Result<TextureHandle> VulkanDevice::createTexture(const TextureDesc& desc) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("createTexture"));
  POSTFX_TRY(detail::checkSize(s, desc.width, desc.height, "createTexture"));
  if (detail::formatIndex(desc.format) >= detail::kFormatCount) {
    return makeError(ErrorCode::InvalidArgument, "createTexture: unknown postfx::Format value");
  }
  POSTFX_TRY(detail::checkFeatures(s.formatFeatures[detail::formatIndex(desc.format)],
                                   detail::kTextureFeatures, desc.format, "createTexture"));
  const TextureHandle handle{s.nextTextureId};
  const std::string name = detail::textureName(handle);
  TextureRec t;
  t.desc = desc;
  t.vkFormat = detail::toVkFormat(desc.format);
  VkImageCreateInfo ii{VK_STRUCTURE_TYPE_IMAGE_CREATE_INFO};
  ii.imageType = VK_IMAGE_TYPE_2D;
  ii.format = t.vkFormat;
  ii.extent = {desc.width, desc.height, 1};
  ii.mipLevels = 1;
  ii.arrayLayers = 1;
  ii.samples = VK_SAMPLE_COUNT_1_BIT;
  ii.tiling = VK_IMAGE_TILING_OPTIMAL;
  ii.usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_COLOR_ATTACHMENT_BIT |
             VK_IMAGE_USAGE_TRANSFER_SRC_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ii.sharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ii.initialLayout = VK_IMAGE_LAYOUT_UNDEFINED;
  if (VkResult r = vkCreateImage(s.device, &ii, s.allocator, &t.image); r != VK_SUCCESS) {
    return detail::vkFailure("vkCreateImage", name, r);
  }
  auto fail = [&](Error e) -> Result<TextureHandle> {
    Garbage g;
    g.image = t.image;
    g.memory = t.memory;
    g.view = t.view;
    s.retire(g);  // at once, unless a submission that may still run (a timed-out wait) uses it
    return e;
  };
  VkMemoryRequirements req;
  vkGetImageMemoryRequirements(s.device, t.image, &req);
  auto type = detail::findMemoryType(s.memProps, req.memoryTypeBits, 0,
                                     VK_MEMORY_PROPERTY_DEVICE_LOCAL_BIT, name);
  if (!type) return fail(type.error());
  VkMemoryAllocateInfo ai{VK_STRUCTURE_TYPE_MEMORY_ALLOCATE_INFO};
  ai.allocationSize = req.size;
  ai.memoryTypeIndex = *type;
  if (VkResult r = vkAllocateMemory(s.device, &ai, s.allocator, &t.memory); r != VK_SUCCESS) {
    t.memory = VK_NULL_HANDLE;
    return fail(detail::vkFailure("vkAllocateMemory", name, r));
  }
  if (VkResult r = vkBindImageMemory(s.device, t.image, t.memory, 0); r != VK_SUCCESS) {
    return fail(detail::vkFailure("vkBindImageMemory", name, r));
  }
  if (Status st = detail::createView(s, t, name); !st) return fail(st.error());
  // Recorded in postfx's own command buffer and submitted at once, so the
  // texture reaches the queue initialised before anything can touch it
  // (inside a host frame: ahead of the host's command buffer), and a
  // submission that fails fails this call: no live texture is ever left
  // with its clear and layout transition lost.
  if (Status st = s.beginRecording(); !st) return fail(st.error());
  VkCommandBuffer* cmd = &s.cmd;
  // Contents zero (transparent black) until uploaded or drawn: fresh memory
  // may hold anything, including the process's heap, and a pass that writes
  // no pixel must not show it (the contract in device.hpp). Then the layout
  // is the contract's.
  detail::imageBarrier(*cmd, t.image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_PIPELINE_STAGE_TOP_OF_PIPE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT);
  const VkClearColorValue zero{};
  VkImageSubresourceRange all{VK_IMAGE_ASPECT_COLOR_BIT, 0, 1, 0, 1};
  vkCmdClearColorImage(*cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, &zero, 1, &all);
  detail::imageBarrier(*cmd, t.image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT, detail::kUseStages, detail::kReadAccess);
  if (Status st = s.submitAndWait("createTexture"); !st) return fail(st.error());
  s.nameObject(VK_OBJECT_TYPE_IMAGE, detail::handleBits(t.image), name);
  s.textures.emplace(handle.id, t);
  ++s.nextTextureId;
  return handle;
}

Result<TextureHandle> VulkanDevice::importImage(const ImportedImage& image) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("importImage"));
  if (image.image == VK_NULL_HANDLE) {
    return makeError(ErrorCode::InvalidArgument, "importImage: ImportedImage::image is VK_NULL_HANDLE");
  }
  POSTFX_TRY(detail::checkSize(s, image.width, image.height, "importImage"));
  const auto format = detail::fromVkFormat(image.format);
  if (!format) {
    return makeError(ErrorCode::Unsupported,
                     "importImage: VkFormat " + std::to_string(static_cast<int>(image.format)) +
                         " is not one of R8G8B8A8_UNORM, R8G8B8A8_SRGB, R16G16B16A16_SFLOAT, "
                         "R32G32B32A32_SFLOAT");
  }
  POSTFX_TRY(detail::checkFeatures(s.formatFeatures[detail::formatIndex(*format)],
                                   detail::kTextureFeatures, *format, "importImage"));
  const TextureHandle handle{s.nextTextureId};
  TextureRec t;
  t.desc = TextureDesc{image.width, image.height, *format};
  t.vkFormat = image.format;
  t.image = image.image;
  t.imported = true;
  POSTFX_TRY(detail::createView(s, t, "imported " + detail::textureName(handle)));
  s.textures.emplace(handle.id, t);
  ++s.nextTextureId;
  return handle;
}

void VulkanDevice::destroyTexture(TextureHandle texture) {
  detail::State& s = *s_;
  auto it = s.textures.find(texture.id);
  if (it == s.textures.end()) return;
  Garbage g;
  g.framebuffer = it->second.framebuffer;
  g.view = it->second.view;
  if (!it->second.imported) {
    g.image = it->second.image;
    g.memory = it->second.memory;
  }
  s.textures.erase(it);
  s.retire(g);  // deferred while recorded work may use it
}

Result<VkImage> VulkanDevice::nativeImage(TextureHandle texture) const {
  const TextureRec* t = s_->findTexture(texture);
  if (t == nullptr) {
    return makeError(ErrorCode::InvalidHandle,
                     "nativeImage: " + detail::textureName(texture) + " is not a live texture of this device");
  }
  return t->image;
}

Result<TextureDesc> VulkanDevice::describe(TextureHandle texture) const {
  const TextureRec* t = s_->findTexture(texture);
  if (t == nullptr) {
    return makeError(ErrorCode::InvalidHandle,
                     "describe: " + detail::textureName(texture) + " is not a live texture of this device");
  }
  return t->desc;
}

Status VulkanDevice::upload(TextureHandle texture, std::span<const uint8_t> bytes) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("upload"));
  const TextureRec* t = s.findTexture(texture);
  if (t == nullptr) {
    return makeError(ErrorCode::InvalidHandle,
                     "upload: " + detail::textureName(texture) + " is not a live texture of this device");
  }
  const size_t size = size_t{t->desc.width} * t->desc.height * bytesPerPixel(t->desc.format);
  if (bytes.size() != size) {
    return makeError(ErrorCode::InvalidArgument,
                     "upload: " + detail::textureName(texture) + " needs " + std::to_string(size) +
                         " bytes, got " + std::to_string(bytes.size()));
  }
  POSTFX_TRY(detail::ensureHostBuffer(s, s.staging, size, VK_BUFFER_USAGE_TRANSFER_SRC_BIT, false,
                                      "upload staging buffer"));
  std::memcpy(s.staging.mapped, bytes.data(), size);  // coherent; made visible by vkQueueSubmit
  POSTFX_TRY(s.beginRecording());
  detail::imageBarrier(s.cmd, t->image, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       detail::kUseStages, detail::kNoAccess, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT);
  const VkBufferImageCopy region = detail::wholeImage(t->desc);
  vkCmdCopyBufferToImage(s.cmd, s.staging.buffer, t->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1,
                         &region);
  detail::imageBarrier(s.cmd, t->image, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT,
                       VK_ACCESS_TRANSFER_WRITE_BIT, detail::kUseStages, detail::kReadAccess);
  return s.submitAndWait("upload");  // the staging buffer is free again afterwards
}

Status VulkanDevice::download(TextureHandle texture, std::span<uint8_t> bytes) {
  detail::State& s = *s_;
  POSTFX_TRY(s.usable("download"));
  if (s.hostCmd != VK_NULL_HANDLE) {
    return makeError(ErrorCode::InvalidArgument,
                     "download: inside a host frame (beginFrame..endFrame) the frame's draws have not run yet; "
                     "download after the host's submission of the frame completed, outside a frame");
  }
  const TextureRec* t = s.findTexture(texture);
  if (t == nullptr) {
    return makeError(ErrorCode::InvalidHandle,
                     "download: " + detail::textureName(texture) + " is not a live texture of this device");
  }
  const size_t size = size_t{t->desc.width} * t->desc.height * bytesPerPixel(t->desc.format);
  if (bytes.size() != size) {
    return makeError(ErrorCode::InvalidArgument,
                     "download: " + detail::textureName(texture) + " needs " + std::to_string(size) +
                         " bytes, got " + std::to_string(bytes.size()));
  }
  POSTFX_TRY(detail::ensureHostBuffer(s, s.readback, size, VK_BUFFER_USAGE_TRANSFER_DST_BIT, true,
                                      "download readback buffer"));
  POSTFX_TRY(s.beginRecording());
  detail::imageBarrier(s.cmd, t->image, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
                       VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, detail::kUseStages, detail::kNoAccess,
                       VK_PIPELINE_STAGE_TRANSFER_BIT, VK_ACCESS_TRANSFER_READ_BIT);
  const VkBufferImageCopy region = detail::wholeImage(t->desc);
  vkCmdCopyImageToBuffer(s.cmd, t->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, s.readback.buffer, 1,
                         &region);
  VkBufferMemoryBarrier toHost{VK_STRUCTURE_TYPE_BUFFER_MEMORY_BARRIER};
  toHost.srcAccessMask = VK_ACCESS_TRANSFER_WRITE_BIT;
  toHost.dstAccessMask = VK_ACCESS_HOST_READ_BIT;
  toHost.srcQueueFamilyIndex = toHost.dstQueueFamilyIndex = VK_QUEUE_FAMILY_IGNORED;
  toHost.buffer = s.readback.buffer;
  toHost.offset = 0;
  toHost.size = size;
  detail::imageBarrier(s.cmd, t->image, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
                       VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_PIPELINE_STAGE_TRANSFER_BIT, 0,
                       detail::kUseStages | VK_PIPELINE_STAGE_HOST_BIT, detail::kReadAccess, &toHost);
  POSTFX_TRY(s.submitAndWait("download"));
  if (!s.readback.coherent) {
    VkMappedMemoryRange range{VK_STRUCTURE_TYPE_MAPPED_MEMORY_RANGE};
    range.memory = s.readback.memory;
    range.offset = 0;
    range.size = VK_WHOLE_SIZE;
    if (VkResult r = vkInvalidateMappedMemoryRanges(s.device, 1, &range); r != VK_SUCCESS) {
      return detail::vkFailure("vkInvalidateMappedMemoryRanges", "download readback buffer", r);
    }
  }
  std::memcpy(bytes.data(), s.readback.mapped, size);
  return okStatus();
}

}  // namespace postfx::vulkan
