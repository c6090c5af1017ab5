// Devices without a window, for the CLI, the benchmarks and the GPU tests:
// one factory, one list of backend names (library postfx::headless).
//
//   "vulkan"    the first suitable Vulkan device (lavapipe here), postfx's own
//               instance/device/queue (vulkan::createHeadlessDevice)
//   "gl-spirv"  OpenGL 4.5 core on an OSMesa context, GL_ARB_gl_spirv
//   "gl-glsl"   the same, shaders through SPIRV-Cross GLSL 450
//   "gl"        the same, ShaderPath::Auto (GL_ARB_gl_spirv when advertised):
//               the CLI's --backend gl; not in backendNames()
//
// Validation: the Vulkan validation layer (required: creation fails when it is
// missing) or a KHR_debug callback on GL; debugMessages() returns what they
// reported. Tools run without it, tests with it.
//
// Threading and lifetime: a HeadlessDevice owns its context; device() on GL
// first makes that context current on the calling thread, so call device()
// before each use after another context was made current. Chains made on the
// device must be destroyed before it. Destruction (GL: made current first,
// device before context) must happen before exit handlers run: Mesa tears its
// own state down at exit, after which OSMesa calls crash.
#pragma once

#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/error.hpp"

namespace postfx::headless {

// The backends this build has, in the order tools and tests list them
// ("vulkan", "gl-spirv", "gl-glsl"; only those built).
const std::vector<std::string>& backendNames();

// The name without its dash ("gl-spirv" -> "glspirv"): test parameter names
// and ctest prefixes (vulkan., glspirv., glglsl.), which allow no '-'.
std::string identifier(std::string_view name);

struct Options {
  // Vulkan validation layer / GL KHR_debug capture.
  bool validation = false;
  // Named in the error for a backend this build lacks ("... not built into
  // this postfx").
  std::string program = "postfx";
};

class HeadlessDevice {
 public:
  virtual ~HeadlessDevice() = default;
  // The device; for GL, makes its context current on the calling thread first.
  virtual Device& device() = 0;
  // Validation / KHR_debug messages captured since creation (none without
  // Options::validation).
  virtual std::vector<std::string> debugMessages() const = 0;
  // The name it was created by.
  const std::string& name() const { return name_; }

 protected:
  explicit HeadlessDevice(std::string name) : name_(std::move(name)) {}

 private:
  std::string name_;
};

// Creates the named backend. Errors name it: "backend 'gl': OsmesaContext:
// ...", "backend 'vulkan': vkCreateInstance failed ...".
Result<std::unique_ptr<HeadlessDevice>> create(std::string_view name, const Options& options = {});

}  // namespace postfx::headless
