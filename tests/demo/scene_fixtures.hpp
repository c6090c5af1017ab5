// Small hand-built Scenes for the demo's scene tests (no glTF file involved).
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <algorithm>
#include <initializer_list>
#include <vector>

#include "scene/scene_model.hpp"

namespace postfx::demo::test {

// Adds a node (parent -1: a root of the default scene) and returns its index.
inline int addNode(Scene& s, int parent, glm::vec3 translation = glm::vec3(0.0f)) {
  Node n;
  n.parent = parent;
  n.translation = translation;
  s.nodes.push_back(n);
  const int i = static_cast<int>(s.nodes.size()) - 1;
  if (parent >= 0) s.nodes[static_cast<size_t>(parent)].children.push_back(i);
  else s.roots.push_back(i);
  return i;
}

// Adds a one-channel animation: keys `times`, flattened `values` (per key
// `components` floats, x3 for CUBICSPLINE).
inline void addChannel(Scene& s, int node, AnimPath path, Interpolation interp, std::vector<float> times,
                       std::vector<float> values, uint32_t components) {
  Animation a;
  AnimationSampler smp;
  smp.input = std::move(times);
  smp.output = std::move(values);
  smp.interpolation = interp;
  smp.components = components;
  a.duration = smp.input.back();
  a.samplers.push_back(smp);
  a.channels.push_back(AnimationChannel{node, path, 0});
  s.animations.push_back(a);
}

// A quaternion (x, y, z, w order, as glTF stores it) of `angle` about `axis`.
inline std::vector<float> quatXyzw(float angle, glm::vec3 axis) {
  const glm::quat q = glm::angleAxis(angle, glm::normalize(axis));
  return {q.x, q.y, q.z, q.w};
}

// A primitive from positions (normals +Z, uv 0, one triangle per 3 vertices
// or a degenerate list repeating vertex 0 for fewer).
inline Primitive makePrimitive(std::vector<glm::vec3> positions) {
  Primitive p;
  p.normals.assign(positions.size(), glm::vec3(0, 0, 1));
  p.uv0.assign(positions.size(), glm::vec2(0.0f));
  for (uint32_t i = 0; i < positions.size(); ++i) p.indices.push_back(i);
  while (p.indices.size() % 3 != 0) p.indices.push_back(0);
  p.positions = std::move(positions);
  return p;
}

inline int addMesh(Scene& s, std::vector<Primitive> prims) {
  Mesh m;
  m.primitives = std::move(prims);
  size_t targets = 0;
  for (const Primitive& p : m.primitives) targets = std::max(targets, p.targets.size());
  m.weights.assign(targets, 0.0f);
  s.meshes.push_back(m);
  return static_cast<int>(s.meshes.size()) - 1;
}

inline std::vector<float> cat(std::initializer_list<std::vector<float>> parts) {
  std::vector<float> out;
  for (const auto& p : parts) out.insert(out.end(), p.begin(), p.end());
  return out;
}

}  // namespace postfx::demo::test
