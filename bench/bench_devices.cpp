#include "bench_devices.hpp"

#include <map>
#include <memory>

namespace postfx::bench {
namespace {

std::map<std::string, std::unique_ptr<Backend>>& backends() {
  static std::map<std::string, std::unique_ptr<Backend>> all;
  return all;
}

}  // namespace

std::vector<std::string> backendNames() { return headless::backendNames(); }

Result<Backend*> backend(const std::string& name) {
  auto& slot = backends()[name];
  if (!slot) {
    headless::Options options;
    options.validation = false;  // a benchmark measures postfx, not the layer
    options.program = "postfx_bench";
    auto created = headless::create(name, options);
    if (!created) {
      backends().erase(name);
      return created.error();
    }
    slot = std::move(*created);
  }
  return slot.get();
}

void releaseBackends() { backends().clear(); }

}  // namespace postfx::bench
