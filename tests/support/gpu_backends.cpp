#include "support/gpu_backends.hpp"

#include <dlfcn.h>
#include <gtest/gtest.h>

#include <map>

namespace postfx::testing {

std::unique_ptr<TestBackend> createTestBackend(const std::string& name, std::string& error) {
  for (const std::string& headlessName : headless::backendNames()) {
    if (headless::identifier(headlessName) != name) continue;
    headless::Options options;
    options.validation = true;
    auto created = headless::create(headlessName, options);
    if (!created) {
      error = created.error().describe();
      return nullptr;
    }
    return std::move(*created);
  }
  error = "unknown backend '" + name + "'";
  return nullptr;
}

namespace {

std::map<std::string, std::unique_ptr<TestBackend>>& sharedBackends() {
  static std::map<std::string, std::unique_ptr<TestBackend>> backends;
  return backends;
}

// Releases the shared backends when the tests end, before exit handlers run:
// Mesa tears its own state down at exit, after which OSMesa calls crash.
class ReleaseBackends final : public ::testing::Environment {
 public:
  void TearDown() override { sharedBackends().clear(); }
};
[[maybe_unused]] ::testing::Environment* const kReleaseBackends =
    ::testing::AddGlobalTestEnvironment(new ReleaseBackends);

}  // namespace

TestBackend& sharedBackend(const std::string& name) {
  auto& slot = sharedBackends()[name];
  if (!slot) {
    std::string error;
    slot = createTestBackend(name, error);
    if (!slot) {
      ADD_FAILURE() << "cannot create backend " << name << ": " << error;
      std::abort();
    }
  }
  return *slot;
}

}  // namespace postfx::testing
