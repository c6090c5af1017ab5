// The scene shader's SPIR-V (demo/shaders/scene.hlsl), compiled at build time
// by postfx-shaderc and embedded: one vertex stage, one fragment variant per
// set of scene buffers (16).
#pragma once

#include <cstdint>
#include <span>

#include "render/render_types.hpp"

namespace postfx::demo {

// Entry "VSMain", writing every varying (including the previous-frame clip
// position that only velocity reads): links with every fragment variant.
std::span<const uint32_t> sceneVertexShader();
// Entry "VSMain" writing exactly what sceneFragmentShader(buffers) reads (no
// previous-frame clip position without velocity), so a validation layer sees
// no unconsumed output.
std::span<const uint32_t> sceneVertexShader(const BufferSet& buffers);
// Entry "PSMain"; outputs: colour at location 0, then each buffer in
// `buffers` in the order depth, normals, velocity, masks.
std::span<const uint32_t> sceneFragmentShader(const BufferSet& buffers);

// Attachment index of each buffer in a pass drawing `buffers` (colour is 0),
// -1 when absent: the order the fragment variant writes them.
struct AttachmentSlots {
  int depth = -1, normals = -1, velocity = -1, masks = -1;
  uint32_t colorCount = 1;  // colour attachments in all
};
AttachmentSlots attachmentSlots(const BufferSet& buffers);

}  // namespace postfx::demo
