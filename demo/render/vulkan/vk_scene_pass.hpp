// The scene pass: one classic VkRenderPass per BufferSet (colour, then the
// set's buffers in attachmentSlots() order, then a D32_SFLOAT z-buffer), the
// attachment images and framebuffer of the current size and set, and one
// graphics pipeline per (BufferSet variant, culling; the vertex variant
// matching the fragment one) — all created lazily and
// cached, so a steady-state frame creates nothing.
//
// Fixed-function state (the GL renderer must match it exactly, the two must
// give identical pixels):
// - clears: colour = FrameDesc::sky, every other buffer 0, z-buffer 1.0;
// - depth test LESS, depth write on; blending off, all channels written;
// - single-sided materials cull back faces; double-sided cull nothing;
// - front face: glTF's counter-clockwise. With `proj` flipping y (NDC y = -1
//   on memory row 0) and Vulkan's framebuffer-space area sign (y down), a
//   triangle counter-clockwise as the camera sees it has positive area, so it
//   is VK_FRONT_FACE_COUNTER_CLOCKWISE (the test renders both windings). GL,
//   with glClipControl(GL_LOWER_LEFT, GL_ZERO_TO_ONE) and the same flipped
//   proj, sees that triangle clockwise in window space: it needs
//   glFrontFace(GL_CW) for the same result.
// - viewport (0, 0, width, height), depth range [0, 1], scissor = the target.
//
// Layout contract: the imported attachments (colour and the set's buffers)
// are in SHADER_READ_ONLY_OPTIMAL before and after the pass (initial and
// final layout), as postfx's importImage requires; the pass's external
// dependencies make its writes visible to fragment-shader and transfer reads.
#pragma once

#include <vulkan/vulkan.h>

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "postfx/error.hpp"
#include "render/demo_backend.hpp"
#include "render/render_types.hpp"
#include "render/vulkan/vk_context.hpp"
#include "render/vulkan/vk_resources.hpp"

namespace postfx::demo::vk {

VkFormat vkFormatOf(Format f);
constexpr VkFormat kZBufferFormat = VK_FORMAT_D32_SFLOAT;
constexpr uint32_t kSceneBufferCount = 5;  // indexed by SceneBuffer

class ScenePass {
 public:
  static Result<std::unique_ptr<ScenePass>> create(Context& ctx);
  ~ScenePass();
  ScenePass(const ScenePass&) = delete;
  ScenePass& operator=(const ScenePass&) = delete;

  // (Re)creates the attachment images and framebuffer when the size or the
  // set differs from the current ones (returns true then), else nothing.
  // New imported attachments are put in SHADER_READ_ONLY_OPTIMAL before this
  // returns. `stats` counts every image created (z-buffer included).
  Result<bool> ensureTargets(uint32_t width, uint32_t height, const BufferSet& set, RenderStats& stats);
  bool needsTargets(uint32_t width, uint32_t height, const BufferSet& set) const {
    return !framebuffer_ || width != width_ || height != height_ || !(set == set_);
  }
  // Replaced images are kept until the caller says the device no longer
  // refers to them: postfx releases its views of a destroyed import only
  // when the host frame after the destruction begins (framesInFlight = 1),
  // and a view must not outlive its image.
  void releaseRetired() { retired_.clear(); }

  // The image of a buffer of the current set (null when not in it).
  const Image* image(SceneBuffer b) const;
  uint32_t width() const { return width_; }
  uint32_t height() const { return height_; }
  const BufferSet& set() const { return set_; }
  // "color", the set's buffers in slot order, "zbuffer".
  std::vector<std::string> attachmentNames() const;

  Result<VkPipeline> pipeline(bool doubleSided);  // for the current set
  VkPipelineLayout layout() const { return layout_; }
  VkDescriptorSetLayout setLayout() const { return setLayout_; }

  void begin(VkCommandBuffer cmd, const glm::vec4& sky);  // begins the pass, sets viewport/scissor
  void end(VkCommandBuffer cmd);

 private:
  explicit ScenePass(Context& ctx) : ctx_(ctx) {}
  Result<VkRenderPass> renderPass(const BufferSet& set);
  Result<VkShaderModule> module(std::span<const uint32_t> spirv, const char* what);
  void destroyTargets();

  Context& ctx_;
  VkDescriptorSetLayout setLayout_ = VK_NULL_HANDLE;
  VkPipelineLayout layout_ = VK_NULL_HANDLE;
  std::array<VkRenderPass, 16> passes_{};          // by variant index
  std::array<std::array<VkPipeline, 2>, 16> pipelines_{};  // [variant][doubleSided]

  BufferSet set_;
  uint32_t width_ = 0, height_ = 0;
  std::array<Image, kSceneBufferCount> images_;
  Image zbuffer_;
  std::vector<Image> retired_;
  VkFramebuffer framebuffer_ = VK_NULL_HANDLE;
  std::vector<VkClearValue> clears_;  // sized for the current set
};

}  // namespace postfx::demo::vk
