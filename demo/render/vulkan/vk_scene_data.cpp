#include "render/vulkan/vk_scene_data.hpp"

#include <algorithm>
#include <cstring>
#include <string>

#include "render/cel_lookup.hpp"
#include "render/vulkan/vk_scene_pass.hpp"

namespace postfx::demo::vk {
namespace {

Error badScene(const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, "vulkan backend: setScene: " + what);
}
Error badFrame(const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, "vulkan backend: frame: " + what);
}

Result<VkSampler> makeSampler(Context& ctx, VkFilter filter, VkSamplerAddressMode mode, const char* what) {
  VkSamplerCreateInfo si{VK_STRUCTURE_TYPE_SAMPLER_CREATE_INFO};
  si.magFilter = si.minFilter = filter;
  si.mipmapMode = VK_SAMPLER_MIPMAP_MODE_NEAREST;
  si.addressModeU = si.addressModeV = si.addressModeW = mode;
  si.maxLod = 0.0f;  // no mips
  VkSampler s = VK_NULL_HANDLE;
  DEMO_VK_CHECK(vkCreateSampler(ctx.device, &si, nullptr, &s), what);
  return s;
}

}  // namespace

Result<std::unique_ptr<SceneData>> SceneData::create(Context& ctx, VkDescriptorSetLayout setLayout) {
  std::unique_ptr<SceneData> d(new SceneData(ctx, setLayout));
  POSTFX_TRY(d->createFixed());
  return d;
}

SceneData::~SceneData() {
  if (pool_) vkDestroyDescriptorPool(ctx_.device, pool_, nullptr);
  if (materialSampler_) vkDestroySampler(ctx_.device, materialSampler_, nullptr);
  if (celSampler_) vkDestroySampler(ctx_.device, celSampler_, nullptr);
}

Status SceneData::createFixed() {
  auto ms = makeSampler(ctx_, VK_FILTER_LINEAR, VK_SAMPLER_ADDRESS_MODE_REPEAT, "the material sampler");
  if (!ms) return ms.error();
  materialSampler_ = *ms;
  auto cs = makeSampler(ctx_, VK_FILTER_NEAREST, VK_SAMPLER_ADDRESS_MODE_CLAMP_TO_EDGE, "the cel lookup sampler");
  if (!cs) return cs.error();
  celSampler_ = *cs;
  const VkImageUsageFlags usage = VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT;
  auto white = Image::create(ctx_, 1, 1, VK_FORMAT_R8G8B8A8_SRGB, usage, VK_IMAGE_ASPECT_COLOR_BIT,
                             "the 1x1 white texture");
  if (!white) return white.error();
  white_ = std::move(*white);
  const uint8_t texel[4] = {255, 255, 255, 255};
  POSTFX_TRY(uploadImage(ctx_, white_, texel, "the 1x1 white texture"));
  auto cel = Image::create(ctx_, kCelLookupWidth, 1, VK_FORMAT_R8G8B8A8_UNORM, usage, VK_IMAGE_ASPECT_COLOR_BIT,
                           "the cel lookup");
  if (!cel) return cel.error();
  cel_ = std::move(*cel);
  const std::vector<uint8_t> initial = celLookup(3);
  POSTFX_TRY(uploadImage(ctx_, cel_, initial, "the cel lookup"));
  celSteps_ = 3;
  auto staging = Buffer::create(ctx_, initial.size(), VK_BUFFER_USAGE_TRANSFER_SRC_BIT, true, "the cel lookup staging");
  if (!staging) return staging.error();
  celStaging_ = std::move(*staging);
  const VkDeviceSize align = std::max<VkDeviceSize>(1, ctx_.props.limits.minUniformBufferOffsetAlignment);
  stride_ = (sizeof(DrawUniforms) + align - 1) / align * align;
  return okStatus();
}

Status SceneData::validate(const RenderScene& scene) const {
  if (scene.materials.empty()) return badScene("the scene has no material (at least the default one is required)");
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const RenderImage& img = scene.images[i];
    if (img.width == 0 || img.height == 0 || img.pixels.size() != size_t(img.width) * img.height * 4) {
      return badScene("image " + std::to_string(i) + " is " + std::to_string(img.width) + "x" +
                      std::to_string(img.height) + " with " + std::to_string(img.pixels.size()) +
                      " bytes (expected width*height*4 > 0)");
    }
  }
  const int images = int(scene.images.size());
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const RenderMaterial& m = scene.materials[i];
    for (int t : {m.baseTexture, m.emissiveTexture}) {
      if (t < -1 || t >= images) {
        return badScene("material " + std::to_string(i) + " names image " + std::to_string(t) + " of " +
                        std::to_string(images));
      }
    }
  }
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const RenderMesh& m = scene.meshes[i];
    const std::string name = "mesh " + std::to_string(i);
    if (m.material >= scene.materials.size()) {
      return badScene(name + " uses material " + std::to_string(m.material) + " of " +
                      std::to_string(scene.materials.size()));
    }
    if (m.indices.size() % 3 != 0) {
      return badScene(name + " has " + std::to_string(m.indices.size()) + " indices (not a triangle list)");
    }
    for (size_t k = 0; k < m.indices.size(); ++k) {
      if (m.indices[k] >= m.vertices.size()) {
        return badScene(name + ": index " + std::to_string(k) + " is " + std::to_string(m.indices[k]) + " of " +
                        std::to_string(m.vertices.size()) + " vertices");
      }
    }
  }
  return okStatus();
}

Status SceneData::setScene(const RenderScene& scene) {
  POSTFX_TRY(validate(scene));
  DEMO_VK_CHECK(vkDeviceWaitIdle(ctx_.device), "setScene");
  meshes_.clear();
  textures_.clear();
  materials_ = scene.materials;
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const RenderImage& src = scene.images[i];
    const std::string what = "scene image " + std::to_string(i);
    auto img = Image::create(ctx_, src.width, src.height, VK_FORMAT_R8G8B8A8_SRGB,
                             VK_IMAGE_USAGE_SAMPLED_BIT | VK_IMAGE_USAGE_TRANSFER_DST_BIT, VK_IMAGE_ASPECT_COLOR_BIT,
                             what.c_str());
    if (!img) return img.error();
    POSTFX_TRY(uploadImage(ctx_, *img, src.pixels, what.c_str()));
    textures_.push_back(std::move(*img));
  }
  for (size_t i = 0; i < scene.meshes.size(); ++i) {
    const RenderMesh& src = scene.meshes[i];
    const std::string what = "mesh " + std::to_string(i);
    Mesh m;
    m.dynamic = src.dynamic;
    m.material = src.material;
    m.indexCount = uint32_t(src.indices.size());
    m.vertexCount = uint32_t(src.vertices.size());
    const auto vbytes = std::span(reinterpret_cast<const uint8_t*>(src.vertices.data()),
                                  src.vertices.size() * sizeof(SceneVertex));
    if (src.dynamic) {
      auto vb = Buffer::create(ctx_, std::max<VkDeviceSize>(vbytes.size(), 4), VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, true,
                               what.c_str());
      if (!vb) return vb.error();
      if (!vbytes.empty()) std::memcpy(vb->data(), vbytes.data(), vbytes.size());
      m.vertices = std::move(*vb);
    } else {
      auto vb = Buffer::upload(ctx_, vbytes, VK_BUFFER_USAGE_VERTEX_BUFFER_BIT, what.c_str());
      if (!vb) return vb.error();
      m.vertices = std::move(*vb);
    }
    const auto ibytes = std::span(reinterpret_cast<const uint8_t*>(src.indices.data()),
                                  src.indices.size() * sizeof(uint32_t));
    auto ib = Buffer::upload(ctx_, ibytes, VK_BUFFER_USAGE_INDEX_BUFFER_BIT, what.c_str());
    if (!ib) return ib.error();
    m.indices = std::move(*ib);
    meshes_.push_back(std::move(m));
  }
  return okStatus();
}

Status SceneData::ensureSlots(size_t draws) {
  if (draws <= sets_.size()) return okStatus();
  const size_t cap = std::max<size_t>({draws, sets_.size() * 2, 16});
  if (pool_) vkDestroyDescriptorPool(ctx_.device, pool_, nullptr);  // the previous frame has completed
  pool_ = VK_NULL_HANDLE;
  sets_.clear();
  ring_.reset();
  auto ring = Buffer::create(ctx_, stride_ * cap, VK_BUFFER_USAGE_UNIFORM_BUFFER_BIT, true, "the draw uniform ring");
  if (!ring) return ring.error();
  ring_ = std::move(*ring);
  const VkDescriptorPoolSize sizes[2] = {{VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER, uint32_t(cap)},
                                         {VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER, uint32_t(cap * 3)}};
  VkDescriptorPoolCreateInfo pi{VK_STRUCTURE_TYPE_DESCRIPTOR_POOL_CREATE_INFO};
  pi.maxSets = uint32_t(cap);
  pi.poolSizeCount = 2;
  pi.pPoolSizes = sizes;
  DEMO_VK_CHECK(vkCreateDescriptorPool(ctx_.device, &pi, nullptr, &pool_), "the scene descriptor pool");
  const std::vector<VkDescriptorSetLayout> layouts(cap, setLayout_);
  VkDescriptorSetAllocateInfo ai{VK_STRUCTURE_TYPE_DESCRIPTOR_SET_ALLOCATE_INFO};
  ai.descriptorPool = pool_;
  ai.descriptorSetCount = uint32_t(cap);
  ai.pSetLayouts = layouts.data();
  sets_.resize(cap);
  DEMO_VK_CHECK(vkAllocateDescriptorSets(ctx_.device, &ai, sets_.data()), "the scene descriptor sets");
  bufferInfos_.resize(cap);
  imageInfos_.resize(cap * 3);
  writes_.resize(cap * 4);
  return okStatus();
}

Status SceneData::validate(const FrameDesc& frame) const {
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    if (frame.draws[i].mesh >= meshes_.size()) {
      return badFrame("draw " + std::to_string(i) + " names mesh " + std::to_string(frame.draws[i].mesh) + " of " +
                      std::to_string(meshes_.size()));
    }
  }
  if (!frame.dynamicVertices.empty() && frame.dynamicVertices.size() != meshes_.size()) {
    return badFrame("dynamicVertices has " + std::to_string(frame.dynamicVertices.size()) + " entries for " +
                    std::to_string(meshes_.size()) + " meshes");
  }
  for (size_t i = 0; i < frame.dynamicVertices.size(); ++i) {
    const auto& v = frame.dynamicVertices[i];
    if (v.empty()) continue;  // keeps the vertices it has
    if (!meshes_[i].dynamic) return badFrame("dynamicVertices[" + std::to_string(i) + "] given for a static mesh");
    if (v.size() != meshes_[i].vertexCount) {
      return badFrame("dynamicVertices[" + std::to_string(i) + "] has " + std::to_string(v.size()) +
                      " vertices, the mesh " + std::to_string(meshes_[i].vertexCount));
    }
  }
  return okStatus();
}

void SceneData::writeCelLookup(VkCommandBuffer cmd, uint32_t steps) {
  const std::vector<uint8_t> lookup = celLookup(steps);  // only when the step count changes
  std::memcpy(celStaging_.data(), lookup.data(), lookup.size());
  imageBarrier(cmd, cel_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL,
               VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 0, VK_ACCESS_TRANSFER_WRITE_BIT,
               VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT, VK_PIPELINE_STAGE_TRANSFER_BIT);
  VkBufferImageCopy region{};
  region.imageSubresource = {VK_IMAGE_ASPECT_COLOR_BIT, 0, 0, 1};
  region.imageExtent = {kCelLookupWidth, 1, 1};
  vkCmdCopyBufferToImage(cmd, celStaging_.handle(), cel_.handle(), VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL, 1, &region);
  imageBarrier(cmd, cel_.handle(), VK_IMAGE_ASPECT_COLOR_BIT, VK_IMAGE_LAYOUT_TRANSFER_DST_OPTIMAL,
               VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL, VK_ACCESS_TRANSFER_WRITE_BIT, VK_ACCESS_SHADER_READ_BIT,
               VK_PIPELINE_STAGE_TRANSFER_BIT, VK_PIPELINE_STAGE_FRAGMENT_SHADER_BIT);
  celSteps_ = steps;
}

Status SceneData::prepare(VkCommandBuffer cmd, const FrameDesc& frame, uint32_t width, uint32_t height) {
  POSTFX_TRY(validate(frame));
  POSTFX_TRY(ensureSlots(frame.draws.size()));
  const uint32_t steps = std::clamp<uint32_t>(frame.shading.celSteps, 2, 16);
  if (steps != celSteps_) writeCelLookup(cmd, steps);
  for (size_t i = 0; i < frame.dynamicVertices.size(); ++i) {
    const auto& v = frame.dynamicVertices[i];
    if (!v.empty()) std::memcpy(meshes_[i].vertices.data(), v.data(), v.size() * sizeof(SceneVertex));
  }
  const size_t n = frame.draws.size();
  for (size_t i = 0; i < n; ++i) {
    const DrawCall& draw = frame.draws[i];
    const RenderMaterial& material = materials_[meshes_[draw.mesh].material];
    const DrawUniforms u = drawUniforms(frame, draw, material, width, height);
    std::memcpy(ring_.data() + i * stride_, &u, sizeof(u));
    bufferInfos_[i] = {ring_.handle(), i * stride_, sizeof(DrawUniforms)};
    auto texture = [&](int index) { return index >= 0 ? textures_[size_t(index)].view() : white_.view(); };
    imageInfos_[i * 3 + 0] = {materialSampler_, texture(material.baseTexture), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    imageInfos_[i * 3 + 1] = {materialSampler_, texture(material.emissiveTexture),
                              VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    imageInfos_[i * 3 + 2] = {celSampler_, cel_.view(), VK_IMAGE_LAYOUT_SHADER_READ_ONLY_OPTIMAL};
    for (uint32_t b = 0; b < 4; ++b) {
      VkWriteDescriptorSet& w = writes_[i * 4 + b];
      w = {VK_STRUCTURE_TYPE_WRITE_DESCRIPTOR_SET};
      w.dstSet = sets_[i];
      w.dstBinding = b;
      w.descriptorCount = 1;
      if (b == 0) {
        w.descriptorType = VK_DESCRIPTOR_TYPE_UNIFORM_BUFFER;
        w.pBufferInfo = &bufferInfos_[i];
      } else {
        w.descriptorType = VK_DESCRIPTOR_TYPE_COMBINED_IMAGE_SAMPLER;
        w.pImageInfo = &imageInfos_[i * 3 + b - 1];
      }
    }
  }
  if (n > 0) vkUpdateDescriptorSets(ctx_.device, uint32_t(n * 4), writes_.data(), 0, nullptr);
  return okStatus();
}

Result<uint32_t> SceneData::record(VkCommandBuffer cmd, const FrameDesc& frame, ScenePass& pass) {
  uint32_t drawn = 0;
  VkPipeline bound = VK_NULL_HANDLE;
  for (size_t i = 0; i < frame.draws.size(); ++i) {
    const Mesh& mesh = meshes_[frame.draws[i].mesh];
    if (mesh.indexCount == 0) continue;
    auto pipeline = pass.pipeline(materials_[mesh.material].doubleSided);
    if (!pipeline) return pipeline.error();
    if (*pipeline != bound) {
      vkCmdBindPipeline(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, *pipeline);
      bound = *pipeline;
    }
    const VkBuffer vb = mesh.vertices.handle();
    const VkDeviceSize offset = 0;
    vkCmdBindVertexBuffers(cmd, 0, 1, &vb, &offset);
    vkCmdBindIndexBuffer(cmd, mesh.indices.handle(), 0, VK_INDEX_TYPE_UINT32);
    vkCmdBindDescriptorSets(cmd, VK_PIPELINE_BIND_POINT_GRAPHICS, pass.layout(), 0, 1, &sets_[i], 0, nullptr);
    vkCmdDrawIndexed(cmd, mesh.indexCount, 1, 0, 0, 0);
    ++drawn;
  }
  return drawn;
}

}  // namespace postfx::demo::vk
