// The windowed path: a FIFO swapchain on the Context's surface, the chain's
// output blitted into the acquired image (vkCmdBlitImage converts the float
// output to the sRGB swapchain format), presented after the frame. Recreated
// when acquire/present report OUT_OF_DATE or SUBOPTIMAL, or when the window's
// framebuffer size changed; a minimised window (size 0) skips presenting.
#pragma once

#include <vulkan/vulkan.h>

#include <memory>
#include <vector>

#include "postfx/error.hpp"
#include "render/vulkan/vk_context.hpp"

struct GLFWwindow;

namespace postfx::demo::vk {

class Swapchain {
 public:
  static Result<std::unique_ptr<Swapchain>> create(Context& ctx, GLFWwindow* window);
  ~Swapchain();
  Swapchain(const Swapchain&) = delete;
  Swapchain& operator=(const Swapchain&) = delete;

  // Acquires the next image (signals acquiredSemaphore()); false: nothing to
  // present this frame (minimised).
  Result<bool> acquire();
  // Records: the acquired image UNDEFINED -> TRANSFER_DST, the blit of `src`
  // (SHADER_READ_ONLY_OPTIMAL, postfx's, put back in that layout), -> PRESENT_SRC.
  void recordBlit(VkCommandBuffer cmd, VkImage src, uint32_t width, uint32_t height);
  VkSemaphore acquiredSemaphore() const { return acquired_; }
  VkSemaphore renderedSemaphore() const { return rendered_[index_]; }
  // Presents the acquired image after renderedSemaphore().
  Status present();

 private:
  Swapchain(Context& ctx, GLFWwindow* window) : ctx_(ctx), window_(window) {}
  Status build();
  void destroyImages();

  Context& ctx_;
  GLFWwindow* window_;
  VkSwapchainKHR swapchain_ = VK_NULL_HANDLE;
  VkFormat format_ = VK_FORMAT_UNDEFINED;
  VkExtent2D extent_{};
  std::vector<VkImage> images_;
  std::vector<VkSemaphore> rendered_;  // one per image: present may still wait on the last one
  VkSemaphore acquired_ = VK_NULL_HANDLE;
  uint32_t index_ = 0;
  bool stale_ = false;  // recreate before the next acquire
};

}  // namespace postfx::demo::vk
