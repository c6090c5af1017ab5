// The smaa effect's search table ("smaa_search"), computed from its
// definition (generators.hpp, "smaa_search"): how far the end of an edge line
// lies from the last texel pair the edge search fetched with one bilinear
// read, given the two 5-bit codes that read holds.
#include <algorithm>

#include "postfx/generators.hpp"

namespace postfx {

bool smaaDecodePair(int code, SmaaPairBits& bits) {
  if (code < 0 || code > 32) return false;
  int rest = code;
  const auto take = [&](int weight) {
    const bool on = rest >= weight;
    if (on) rest -= weight;
    return on;
  };
  // 21 + 7 + 3 + 1 = 32; each weight exceeds the sum of the smaller ones, so
  // the greedy decode is the only one, and a code it cannot reach is not a
  // bilinear read of 0/1 edges.
  bits.nearMain = take(21);
  bits.farMain = take(7);
  bits.nearOther = take(3);
  bits.farOther = take(1);
  return rest == 0;
}

SmaaSearchStep smaaSearchStep(int lineCode, int crossingCode) {
  SmaaSearchStep s;
  SmaaPairBits line, crossing;
  if (!smaaDecodePair(lineCode, line) || !smaaDecodePair(crossingCode, crossing)) return s;
  // The crossing edges on the near texel's border towards the start, and on
  // the far texel's, in either row along the line.
  const bool crossNear = crossing.nearMain || crossing.nearOther;
  const bool crossFar = crossing.farMain || crossing.farOther;
  // Towards −x/−y the far texel lies before the near one: the near texel's
  // crossing separates them. Towards +x/+y the near texel's crossing is
  // between it and the texel before it, the far texel's between the two.
  s.towardsNegative = line.nearMain ? (line.farMain && !crossNear ? 2 : 1) : 0;
  s.towardsPositive = line.nearMain && !crossNear ? (line.farMain && !crossFar ? 2 : 1) : 0;
  return s;
}

void smaaSearchTable(uint32_t width, uint32_t height, std::span<float> rgba) {
  std::fill(rgba.begin(), rgba.end(), 0.0f);
  for (uint32_t y = 0; y < height && y <= 32; ++y)
    for (uint32_t x = 0; x < width && x <= 32; ++x) {
      const SmaaSearchStep s = smaaSearchStep(int(y), int(x));
      float* t = &rgba[(size_t(y) * width + x) * 4];
      t[0] = float(s.towardsNegative), t[1] = float(s.towardsPositive), t[3] = 1.0f;
    }
}

}  // namespace postfx
