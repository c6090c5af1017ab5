#include "render/vulkan/vk_swapchain.hpp"

#define GLFW_INCLUDE_VULKAN
#include <GLFW/glfw3.h>

#include <algorithm>

#include "render/vulkan/vk_resources.hpp"

namespace postfx::demo::vk {

Result<std::unique_ptr<Swapchain>> Swapchain::create(Context& ctx, GLFWwindow* window) {
  std::unique_ptr<Swapchain> s(new Swapchain(ctx, window));
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  DEMO_VK_CHECK(vkCreateSemaphore(ctx.device, &si, nullptr, &s->acquired_), "the acquire semaphore");
  POSTFX_TRY(s->build());
  return s;
}

Swapchain::~Swapchain() {
  vkDeviceWaitIdle(ctx_.device);
  destroyImages();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device, swapchain_, nullptr);
  if (acquired_) vkDestroySemaphore(ctx_.device, acquired_, nullptr);
}

void Swapchain::destroyImages() {
  for (VkSemaphore s : rendered_) vkDestroySemaphore(ctx_.device, s, nullptr);
  rendered_.clear();
  images_.clear();
}

Status Swapchain::build() {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  VkSurfaceCapabilitiesKHR caps;
  DEMO_VK_CHECK(vkGetPhysicalDeviceSurfaceCapabilitiesKHR(ctx_.physical, ctx_.surface, &caps), "the window surface");
  if (!(caps.supportedUsageFlags & VK_IMAGE_USAGE_TRANSFER_DST_BIT)) {
    return makeError(ErrorCode::Unsupported, "vulkan backend: the window's swapchain images cannot be blit targets");
  }
  uint32_t n = 0;
  DEMO_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx_.physical, ctx_.surface, &n, nullptr), "the surface formats");
  std::vector<VkSurfaceFormatKHR> formats(n);
  DEMO_VK_CHECK(vkGetPhysicalDeviceSurfaceFormatsKHR(ctx_.physical, ctx_.surface, &n, formats.data()),
                "the surface formats");
  if (formats.empty()) return makeError(ErrorCode::Unsupported, "vulkan backend: the window surface has no format");
  VkSurfaceFormatKHR chosen = formats[0];
  for (const auto& f : formats) {
    if ((f.format == VK_FORMAT_B8G8R8A8_SRGB || f.format == VK_FORMAT_R8G8B8A8_SRGB) &&
        f.colorSpace == VK_COLOR_SPACE_SRGB_NONLINEAR_KHR) {
      chosen = f;
      break;
    }
  }
  VkExtent2D extent = caps.currentExtent;
  if (extent.width == UINT32_MAX) {
    extent.width = std::clamp(uint32_t(std::max(fw, 0)), caps.minImageExtent.width, caps.maxImageExtent.width);
    extent.height = std::clamp(uint32_t(std::max(fh, 0)), caps.minImageExtent.height, caps.maxImageExtent.height);
  }
  extent_ = extent;
  if (extent.width == 0 || extent.height == 0) return okStatus();  // minimised: build later
  uint32_t count = caps.minImageCount + 1;
  if (caps.maxImageCount > 0) count = std::min(count, caps.maxImageCount);
  VkCompositeAlphaFlagBitsKHR alpha = VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR;
  for (VkCompositeAlphaFlagBitsKHR a : {VK_COMPOSITE_ALPHA_OPAQUE_BIT_KHR, VK_COMPOSITE_ALPHA_INHERIT_BIT_KHR,
                                        VK_COMPOSITE_ALPHA_PRE_MULTIPLIED_BIT_KHR,
                                        VK_COMPOSITE_ALPHA_POST_MULTIPLIED_BIT_KHR}) {
    if (caps.supportedCompositeAlpha & a) {
      alpha = a;
      break;
    }
  }
  VkSwapchainCreateInfoKHR ci{VK_STRUCTURE_TYPE_SWAPCHAIN_CREATE_INFO_KHR};
  ci.surface = ctx_.surface;
  ci.minImageCount = count;
  ci.imageFormat = chosen.format;
  ci.imageColorSpace = chosen.colorSpace;
  ci.imageExtent = extent;
  ci.imageArrayLayers = 1;
  ci.imageUsage = VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  ci.imageSharingMode = VK_SHARING_MODE_EXCLUSIVE;
  ci.preTransform = caps.currentTransform;
  ci.compositeAlpha = alpha;
  ci.presentMode = VK_PRESENT_MODE_FIFO_KHR;  // always available
  ci.clipped = VK_TRUE;
  ci.oldSwapchain = swapchain_;
  VkSwapchainKHR created = VK_NULL_HANDLE;
  DEMO_VK_CHECK(vkCreateSwapchainKHR(ctx_.device, &ci, nullptr, &created), "the window swapchain");
  destroyImages();
  if (swapchain_) vkDestroySwapchainKHR(ctx_.device, swapchain_, nullptr);
  swapchain_ = created;
  format_ = chosen.format;
  DEMO_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device, swapchain_, &n, nullptr), "the swapchain images");
  images_.resize(n);
  DEMO_VK_CHECK(vkGetSwapchainImagesKHR(ctx_.device, swapchain_, &n, images_.data()), "the swapchain images");
  rendered_.assign(n, VK_NULL_HANDLE);
  VkSemaphoreCreateInfo si{VK_STRUCTURE_TYPE_SEMAPHORE_CREATE_INFO};
  for (VkSemaphore& s : rendered_) DEMO_VK_CHECK(vkCreateSemaphore(ctx_.device, &si, nullptr, &s), "a present semaphore");
  stale_ = false;
  return okStatus();
}

Result<bool> Swapchain::acquire() {
  int fw = 0, fh = 0;
  glfwGetFramebufferSize(window_, &fw, &fh);
  if (fw <= 0 || fh <= 0) return false;
  for (int attempt = 0; attempt < 2; ++attempt) {
    if (stale_ || !swapchain_ || uint32_t(fw) != extent_.width || uint32_t(fh) != extent_.height) {
      DEMO_VK_CHECK(vkDeviceWaitIdle(ctx_.device), "the swapchain's recreation");
      POSTFX_TRY(build());
      if (!swapchain_ || extent_.width == 0) return false;
    }
    const VkResult r = vkAcquireNextImageKHR(ctx_.device, swapchain_, UINT64_MAX, acquired_, VK_NULL_HANDLE, &index_);
    if (r == VK_SUCCESS) return true;
    if (r == VK_SUBOPTIMAL_KHR) {  // acquired (the semaphore will signal); recreate after presenting
      stale_ = true;
      return true;
    }
    if (r != VK_ERROR_OUT_OF_DATE_KHR) return vkFailure("vkAcquireNextImageKHR", "the window swapchain", r);
    stale_ = true;
  }
  return false;
}

void Swapchain::recordBlit(VkCommandBuffer cmd, VkImage src, uint32_t width, uint32_t height) {
  const VkImage dst = images_[index_];
  imageBarrier(cmd, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, VK_ACCESS_COLOR_ATTACHMENT_WRITE_BIT, VK_ACCESS_TRANSFER_READ_BIT,
               VK_PIPELINE_STAGE_COLOR_ATTACHMENT_OUTPUT_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  imageBarrier(cmd, dst, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_UNDEFINED, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0,
               VK_ACCESS_TRANSFER_WRITE_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkImageBlit blit{};
  blit.srcSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.srcOffsets[1] = {int32_t(width), int32_t(height), 1};
  blit.dstSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  blit.dstOffsets[1] = {int32_t(extent_.width), int32_t(extent_.height), 1};
  const bool same = width == extent_.width && height == extent_.height;
  vkCmdBlitImage(cmd, src, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL, dst, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &blit,
                 same ? VK_FILTER_NEAREST : VK_FILTER_LINEAR);
  imageBarrier(cmd, src, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_SRC_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, 0, VK_ACCESS_SHADER_READ_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT,
               VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  imageBarrier(cmd, dst, VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_PRESENT_SRC_KHR, VK_ACCESS_TRANSFER_WRITE_BIT, 0, VK_PIPELINE_STAGE_TRANSFER_BIT,
               VK_PIPELINE_STAGE_BOTTOM_OF_PIPE_BIT);
}

Status Swapchain::present() {
  VkPresentInfoKHR pi{VK_STRUCTURE_TYPE_PRESENT_INFO_KHR};
  pi.waitSemaphoreCount = 1;
  pi.pWaitSemaphores = &rendered_[index_];
  pi.swapchainCount = 1;
  pi.pSwapchains = &swapchain_;
  pi.pImageIndices = &index_;
  const VkResult r = vkQueuePresentKHR(ctx_.queue, &pi);
  if (r == VK_ERROR_OUT_OF_DATE_KHR || r == VK_SUBOPTIMAL_KHR) {
    stale_ = true;
    return okStatus();
  }
  if (r != VK_SUCCESS) return vkFailure("vkQueuePresentKHR", "the window swapchain", r);
  return okStatus();
}

}  // namespace postfx::demo::vk
