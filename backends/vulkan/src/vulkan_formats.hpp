// postfx::Format <-> VkFormat, and the format-feature checks of the backend.
#pragma once

#include <vulkan/vulkan.h>

#include <cstddef>
#include <optional>
#include <string_view>

#include "postfx/error.hpp"
#include "postfx/format.hpp"

namespace postfx::vulkan::detail {

inline constexpr size_t kFormatCount = 4;
inline constexpr size_t formatIndex(Format f) { return static_cast<size_t>(f); }

VkFormat toVkFormat(Format f);
std::optional<Format> fromVkFormat(VkFormat f);
const char* vkFormatName(VkFormat f);

// Features every texture format needs: sampled, colour attachment, transfer src/dst.
inline constexpr VkFormatFeatureFlags kTextureFeatures =
    VK_FORMAT_FEATURE_SAMPLED_IMAGE_BIT | VK_FORMAT_FEATURE_COLOR_ATTACHMENT_BIT |
    VK_FORMAT_FEATURE_TRANSFER_SRC_BIT | VK_FORMAT_FEATURE_TRANSFER_DST_BIT;

// Unsupported (naming `what`, the format and the missing features) unless
// `have` contains every bit of `need`.
Status checkFeatures(VkFormatFeatureFlags have, VkFormatFeatureFlags need, Format f,
                     std::string_view what);

}  // namespace postfx::vulkan::detail
