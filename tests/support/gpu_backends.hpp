// The backends every GPU test runs on, created headless with their debug
// layers on: Vulkan with the validation layer, GL (OSMesa, both shader paths)
// with a KHR_debug callback. Tests fail on any message they report.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "postfx/device.hpp"

namespace postfx::testing {

// Names as used in test parameters and ctest labels.
inline const std::vector<std::string>& backendNames() {
  static const std::vector<std::string> names = {"vulkan", "glspirv", "glglsl"};
  return names;
}

class TestBackend {
 public:
  virtual ~TestBackend() = default;
  virtual Device& device() = 0;
  // Validation / KHR_debug messages captured since creation.
  virtual std::vector<std::string> debugMessages() const = 0;
};

// Creates the named backend; on failure returns null and sets `error`.
std::unique_ptr<TestBackend> createTestBackend(const std::string& name, std::string& error);

// One backend per name for the whole test binary (contexts are costly to
// create on software rasterizers); created on first use.
TestBackend& sharedBackend(const std::string& name);

}  // namespace postfx::testing
