// A headless device for the CLI: Vulkan on the first suitable GPU, or GL on
// an OSMesa context. Owns whatever context it needed.
#pragma once

#include <memory>
#include <string>

#include "postfx/device.hpp"

namespace postfx::cli {

class HeadlessDevice {
 public:
  virtual ~HeadlessDevice() = default;
  virtual Device& device() = 0;
};

Result<std::unique_ptr<HeadlessDevice>> createHeadless(const std::string& backend);

}  // namespace postfx::cli
