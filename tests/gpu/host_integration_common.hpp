// Host integration tests' shared pieces: the chain they build and how they
// compare its output (used by the Vulkan and GL host tests).
#pragma once

#include <gtest/gtest.h>

#include <iostream>
#include <memory>
#include <string>
#include <vector>

#include "postfx/chain.hpp"
#include "support/compare.hpp"
#include "support/gpu_fixture.hpp"

namespace postfx::testing::host {

inline constexpr uint32_t kWidth = 32;
inline constexpr uint32_t kHeight = 16;
inline const std::vector<std::string> kSteps = {"sepia", "monochrome", "copy"};

// Builds the test chain on `device`; failures fail the test.
inline std::unique_ptr<Chain> makeChain(Device& device, const std::vector<std::string>& steps) {
  auto chain = std::make_unique<Chain>(device, testRegistry());
  for (const auto& s : steps) {
    auto h = chain->insert(s);
    EXPECT_TRUE(h.ok()) << "insert " << s << ": " << (h.ok() ? "" : h.error().describe());
  }
  return chain;
}

// Applies `chain` to `input` and downloads the output (empty on failure).
inline Image applyAndRead(Device& device, Chain& chain, TextureHandle input) {
  auto out = chain.apply({input});
  if (!out) {
    ADD_FAILURE() << "apply: " << out.error().describe();
    return {};
  }
  auto desc = device.describe(*out);
  if (!desc) {
    ADD_FAILURE() << "describe: " << desc.error().describe();
    return {};
  }
  Image img(desc->width, desc->height, desc->format);
  if (auto d = device.download(*out, img.bytes); !d) {
    ADD_FAILURE() << "download: " << d.error().describe();
    return {};
  }
  return img;
}

inline void expectIdentical(const Image& actual, const Image& expected, const char* what) {
  ASSERT_EQ(actual.width, expected.width) << what;
  ASSERT_EQ(actual.height, expected.height) << what;
  ASSERT_EQ(actual.format, expected.format) << what;
  const Difference d = compare(actual, expected);
  std::cout << "  " << what << ": " << describe(d) << "\n";
  EXPECT_EQ(d.differingPixels, 0u) << what << ": " << describe(d);
  EXPECT_TRUE(actual.bytes == expected.bytes) << what;
}


}  // namespace postfx::testing::host
