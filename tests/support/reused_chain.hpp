// One chain applied to many inputs (formats and sizes may vary): building a
// chain compiles its pipelines, which would otherwise dominate a test that
// runs an effect on many images (fxaa, lens effects, smaa).
#pragma once

#include <gtest/gtest.h>

#include <vector>

#include "support/gpu_fixture.hpp"

namespace postfx::testing {

// One frame of `chain` on `input` at `time` seconds: upload to a fresh
// texture, apply, download the output. Empty (and a test failure) on error.
inline Image applyOnce(Device& device, Chain& chain, const Image& input, double time = 0.0) {
  auto tex = device.createTexture({input.width, input.height, input.format});
  if (!tex) {
    ADD_FAILURE() << tex.error().describe();
    return {};
  }
  Image out;
  if (auto up = device.upload(*tex, input.bytes); !up) {
    ADD_FAILURE() << up.error().describe();
  } else if (auto result = chain.apply({*tex, time, 0.0}); !result) {
    ADD_FAILURE() << "apply: " << result.error().describe();
  } else if (auto desc = device.describe(*result); !desc) {
    ADD_FAILURE() << desc.error().describe();
  } else {
    out = Image(desc->width, desc->height, desc->format);
    if (auto down = device.download(*result, out.bytes); !down) {
      ADD_FAILURE() << down.error().describe();
      out = {};
    }
  }
  device.destroyTexture(*tex);
  return out;
}

class ReusedChain {
 public:
  ReusedChain(Device& device, const std::vector<EffectStep>& steps, const ChainOptions& options = {})
      : device_(device), chain_(device, testRegistry(), options) {
    for (const auto& step : steps)
      if (auto h = chain_.insert(step.name, step.params); !h) ADD_FAILURE() << step.name << ": " << h.error().describe();
  }
  // The output of one frame at `time` seconds; empty (and a failure) on error.
  Image run(const Image& in, double time = 0.0) { return applyOnce(device_, chain_, in, time); }

 private:
  Device& device_;
  Chain chain_;
};

}  // namespace postfx::testing
