#include "render/demo_backend.hpp"

namespace postfx::demo {

const char* toString(SceneBuffer b) {
  switch (b) {
    case SceneBuffer::Color: return "color";
    case SceneBuffer::Depth: return "depth";
    case SceneBuffer::Normals: return "normals";
    case SceneBuffer::Velocity: return "velocity";
    case SceneBuffer::Masks: return "masks";
  }
  return "?";
}

Result<std::unique_ptr<DemoBackend>> createBackend(const BackendOptions& options) {
  if (options.backend == "vulkan") return createVulkanBackend(options);
  if (options.backend == "gl") return createGlBackend(options);
  return makeError(ErrorCode::InvalidArgument,
                   "unknown backend '" + options.backend + "' (expected 'vulkan' or 'gl')");
}

}  // namespace postfx::demo
