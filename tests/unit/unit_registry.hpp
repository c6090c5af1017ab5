// The registry the null-device unit tests share: the built-ins plus the test
// effects (tests/effects/), made once per process.
#pragma once

#include "postfx/registry.hpp"

namespace postfx {

inline Registry& unitRegistry() {
  static Registry r = [] {
    Registry reg = Registry::withBuiltins();
    reg.addSearchPath(POSTFX_TEST_EFFECTS_DIR);
    return reg;
  }();
  return r;
}

}  // namespace postfx
