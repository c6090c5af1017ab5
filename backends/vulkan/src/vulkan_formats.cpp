#include "vulkan_formats.hpp"

#include <string>

namespace postfx::vulkan::detail {

VkFormat toVkFormat(Format f) {
  switch (f) {
    case Format::RGBA8_UNORM: return VK_FORMAT_R8G8B8A8_UNORM;
    case Format::RGBA8_SRGB: return VK_FORMAT_R8G8B8A8_SRGB;
    case Format::RGBA16F: return VK_FORMAT_R16G16B16A16_SFLOAT;
    case Format::RGBA32F: return VK_FORMAT_R32G32B32A32_SFLOAT;
  }
  return VK_FORMAT_UNDEFINED;
}

std::optional<Format> fromVkFormat(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_UNORM: return Format::RGBA8_UNORM;
    case VK_FORMAT_R8G8B8A8_SRGB: return Format::RGBA8_SRGB;
    case VK_FORMAT_R16G16B16A16_SFLOAT: return Format::RGBA16F;
    case VK_FORMAT_R32G32B32A32_SFLOAT: return Format::RGBA32F;
    default: return std::nullopt;
  }
}

const char* vkFormatName(VkFormat f) {
  switch (f) {
    case VK_FORMAT_R8G8B8A8_UNORM: return "VK_FORMAT_R8G8B8A8_UNORM";
    case VK_FORMAT_R8G8B8A8_SRGB: return "VK_FORMAT_R8G8B8A8_SRGB";
    case VK_FORMAT_R16G16B16A16_SFLOAT: return "VK_FORMAT_R16G16B16A16_SFLOAT";
    case VK_FORMAT_R32G32B32A32_SFLOAT: return "VK_FORMAT_R32G32B32A32_SFLOAT";
    default: return "an unsupported VkFormat";
  }
}

Status checkFeatures(VkFormatFeatureFlags have, VkFormatFeatureFlags need, Format f,
                     std::string_view what) {
  const VkFormatFeatureFlags missing = need & ~have;
  if (missing == 0) return okStatus();
  std::string names;
  auto add = [&](VkFormatFeatureFlags bit, const char* name) {
    if ((missing & bit) == 0) return;
    if (!names.empty()) names += ", ";
    names += name;
  };
  add(VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT, "SAMPLED_IMAGE");
  add(VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT, "COLOR_ATTACHMENT");
  add(VK_FORMAT_FEATURE_TRANSFER_SRC_BIT, "TRANSFER_SRC");
  add(VK_FORMAT_FEATURE_TRANSFER_DST_BIT, "TRANSFER_DST");
  add(VK_FORMAT_FEATURE_SAMPLED_IMAGE_FILTER_LINEAR_BIT, "SAMPLED_IMAGE_FILTER_LINEAR");
  return makeError(ErrorCode::Unsupported,
                   std::string(what) + ": format " + std::string(toString(f)) + " (" +
                       vkFormatName(toVkFormat(f)) + ") lacks optimal-tiling feature(s) " +
                       names + " on this device");
}

}  // namespace postfx::vulkan::detail
