// The backends every GPU test runs on, created headless by postfx::headless
// with validation on: Vulkan with the validation layer, GL (OSMesa, both
// shader paths) with a KHR_debug callback. Tests fail on any message they
// report.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/support/headless.hpp"

namespace postfx::testing {

// Names as used in test parameters and ctest labels: the headless names
// without their dash ("vulkan", "glspirv", "glglsl").
inline const std::vector<std::string>& backendNames() {
  static const std::vector<std::string> names = [] {
    std::vector<std::string> ids;
    for (const std::string& name : headless::backendNames()) ids.push_back(headless::identifier(name));
    return ids;
  }();
  return names;
}

// device() (GL: made current first) and debugMessages(): the validation /
// KHR_debug messages captured since creation.
using TestBackend = headless::HeadlessDevice;

// Creates the backend of that test name, validation on; on failure returns
// null and sets `error`.
std::unique_ptr<TestBackend> createTestBackend(const std::string& name, std::string& error);

// One backend per name for the whole test binary (contexts are costly to
// create on software rasterizers); created on first use.
TestBackend& sharedBackend(const std::string& name);

}  // namespace postfx::testing
