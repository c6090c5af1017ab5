#include "scene/animation.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

namespace postfx::demo {
namespace {

std::string sceneName(const Scene& scene) { return scene.path.empty() ? std::string("scene") : "'" + scene.path + "'"; }

std::string nodeName(const Scene& scene, int n) {
  std::string s = "node " + std::to_string(n);
  if (n >= 0 && n < static_cast<int>(scene.nodes.size()) && !scene.nodes[static_cast<size_t>(n)].name.empty())
    s += " '" + scene.nodes[static_cast<size_t>(n)].name + "'";
  return s;
}

Error invalid(const Scene& scene, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument, sceneName(scene) + ": " + what);
}

size_t nodeTargetCount(const Scene& scene, const Node& node) {
  if (node.mesh < 0) return 0;
  return morphTargetCount(scene.meshes[static_cast<size_t>(node.mesh)]);
}

double animationDuration(const Animation& anim) {
  if (anim.duration > 0.0f) return anim.duration;
  double d = 0.0;
  for (const AnimationSampler& s : anim.samplers)
    if (!s.input.empty()) d = std::max(d, static_cast<double>(s.input.back()));
  return d;
}

double localTime(const Animation& anim, double t, AnimationClock clock) {
  if (clock == AnimationClock::Clamp) return t;
  const double d = animationDuration(anim);
  if (!(d > 0.0)) return 0.0;
  return t - std::floor(t / d) * d;
}

glm::dquat toQuat(std::span<const double> v) { return glm::dquat(v[3], v[0], v[1], v[2]); }

// Visits the subtree of `root` depth-first (pre-order) into pose order.
void appendSubtree(const Scene& scene, int root, std::vector<int>& order, std::vector<int>& stack) {
  stack.clear();
  stack.push_back(root);
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    order.push_back(n);
    const std::vector<int>& children = scene.nodes[static_cast<size_t>(n)].children;
    for (auto it = children.rbegin(); it != children.rend(); ++it) stack.push_back(*it);  // first child first
  }
}

}  // namespace

size_t morphTargetCount(const Mesh& mesh) {
  size_t n = mesh.weights.size();
  for (const Primitive& p : mesh.primitives) n = std::max(n, p.targets.size());
  return n;
}

Status validateHierarchy(const Scene& scene) {
  const int count = static_cast<int>(scene.nodes.size());
  for (int n = 0; n < count; ++n) {
    const Node& node = scene.nodes[static_cast<size_t>(n)];
    if (node.parent < -1 || node.parent >= count)
      return invalid(scene, nodeName(scene, n) + ": parent " + std::to_string(node.parent) + " out of range (" +
                                std::to_string(count) + " nodes)");
    for (int c : node.children) {
      if (c < 0 || c >= count)
        return invalid(scene, nodeName(scene, n) + ": child " + std::to_string(c) + " out of range (" +
                                  std::to_string(count) + " nodes)");
      if (scene.nodes[static_cast<size_t>(c)].parent != n)
        return invalid(scene, nodeName(scene, n) + ": child " + nodeName(scene, c) + " names parent " +
                                  std::to_string(scene.nodes[static_cast<size_t>(c)].parent));
    }
    if (node.mesh >= static_cast<int>(scene.meshes.size()))
      return invalid(scene, nodeName(scene, n) + ": mesh " + std::to_string(node.mesh) + " out of range");
    if (node.skin >= static_cast<int>(scene.skins.size()))
      return invalid(scene, nodeName(scene, n) + ": skin " + std::to_string(node.skin) + " out of range");
    if (node.camera >= static_cast<int>(scene.cameras.size()))
      return invalid(scene, nodeName(scene, n) + ": camera " + std::to_string(node.camera) + " out of range");
  }
  for (size_t i = 0; i < scene.roots.size(); ++i) {
    const int r = scene.roots[i];
    if (r < 0 || r >= count) return invalid(scene, "root " + std::to_string(r) + " out of range");
    if (scene.nodes[static_cast<size_t>(r)].parent != -1)
      return invalid(scene, "root " + nodeName(scene, r) + " has a parent");
    if (std::find(scene.roots.begin(), scene.roots.begin() + static_cast<std::ptrdiff_t>(i), r) !=
        scene.roots.begin() + static_cast<std::ptrdiff_t>(i))
      return invalid(scene, "root " + nodeName(scene, r) + " listed twice");
  }
  // Each node has one parent and children agree with it, so a node left
  // unvisited after walking down from every parentless node lies on a cycle.
  std::vector<char> seen(static_cast<size_t>(count), 0);
  std::vector<int> stack;
  for (int n = 0; n < count; ++n) {
    if (scene.nodes[static_cast<size_t>(n)].parent != -1) continue;
    stack.assign(1, n);
    while (!stack.empty()) {
      const int m = stack.back();
      stack.pop_back();
      if (seen[static_cast<size_t>(m)]) return invalid(scene, nodeName(scene, m) + " is reached twice in the hierarchy");
      seen[static_cast<size_t>(m)] = 1;
      for (int c : scene.nodes[static_cast<size_t>(m)].children) stack.push_back(c);
    }
  }
  for (int n = 0; n < count; ++n)
    if (!seen[static_cast<size_t>(n)]) return invalid(scene, nodeName(scene, n) + " lies on a cycle of the hierarchy");
  return okStatus();
}

Status validateAnimations(const Scene& scene) {
  for (size_t a = 0; a < scene.animations.size(); ++a) {
    const Animation& anim = scene.animations[a];
    const std::string where = "animation " + std::to_string(a) + (anim.name.empty() ? "" : " '" + anim.name + "'");
    for (size_t s = 0; s < anim.samplers.size(); ++s) {
      const AnimationSampler& smp = anim.samplers[s];
      const std::string at = where + " sampler " + std::to_string(s);
      if (smp.input.empty()) return invalid(scene, at + ": no keys");
      for (size_t k = 0; k < smp.input.size(); ++k) {
        if (!std::isfinite(smp.input[k])) return invalid(scene, at + ": key time " + std::to_string(k) + " not finite");
        if (k > 0 && !(smp.input[k] > smp.input[k - 1]))
          return invalid(scene, at + ": key times not strictly increasing at key " + std::to_string(k));
      }
      if (smp.components == 0) return invalid(scene, at + ": 0 components");
      const size_t per = smp.components * (smp.interpolation == Interpolation::CubicSpline ? 3u : 1u);
      if (smp.output.size() != smp.input.size() * per)
        return invalid(scene, at + ": " + std::to_string(smp.output.size()) + " output values, expected " +
                                  std::to_string(smp.input.size() * per) + " (" + std::to_string(smp.input.size()) +
                                  " keys x " + std::to_string(per) + ")");
    }
    for (size_t c = 0; c < anim.channels.size(); ++c) {
      const AnimationChannel& ch = anim.channels[c];
      const std::string at = where + " channel " + std::to_string(c);
      if (ch.node < 0 || ch.node >= static_cast<int>(scene.nodes.size()))
        return invalid(scene, at + ": node " + std::to_string(ch.node) + " out of range");
      if (ch.sampler < 0 || ch.sampler >= static_cast<int>(anim.samplers.size()))
        return invalid(scene, at + ": sampler " + std::to_string(ch.sampler) + " out of range (" +
                                  std::to_string(anim.samplers.size()) + " samplers)");
      const uint32_t comps = anim.samplers[static_cast<size_t>(ch.sampler)].components;
      const Node& node = scene.nodes[static_cast<size_t>(ch.node)];
      uint32_t expected = 0;
      switch (ch.path) {
        case AnimPath::Translation:
        case AnimPath::Scale: expected = 3; break;
        case AnimPath::Rotation: expected = 4; break;
        case AnimPath::Weights:
          expected = static_cast<uint32_t>(nodeTargetCount(scene, node));
          if (expected == 0) return invalid(scene, at + ": animates the weights of " + nodeName(scene, ch.node) +
                                                       ", which has no morph targets");
          break;
      }
      if (comps != expected)
        return invalid(scene, at + ": sampler has " + std::to_string(comps) + " components, the path needs " +
                                  std::to_string(expected));
    }
  }
  return okStatus();
}

Pose makePose(const Scene& scene) {
  const size_t n = scene.nodes.size();
  Pose pose;
  pose.translation.resize(n);
  pose.rotation.resize(n);
  pose.scale.resize(n);
  pose.weights.resize(n);
  for (size_t i = 0; i < n; ++i) pose.weights[i].resize(nodeTargetCount(scene, scene.nodes[i]));
  pose.local.resize(n, glm::mat4(1.0f));
  pose.world.resize(n, glm::mat4(1.0f));
  pose.order.reserve(n);
  std::vector<int> stack;
  for (int r : scene.roots) appendSubtree(scene, r, pose.order, stack);
  pose.sceneNodeCount = pose.order.size();
  std::vector<char> inOrder(n, 0);
  for (int i : pose.order) inOrder[static_cast<size_t>(i)] = 1;
  for (size_t i = 0; i < n; ++i)
    if (scene.nodes[i].parent == -1 && !inOrder[i]) appendSubtree(scene, static_cast<int>(i), pose.order, stack);
  return pose;
}

glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float u) {
  glm::dquat qa(a), qb(b);
  double d = glm::dot(qa, qb);
  if (d < 0.0) {  // -b is the same rotation as b, the other way round: take the shorter arc
    qb = -qb;
    d = -d;
  }
  glm::dquat r;
  if (d > 0.9999995) {  // nearly parallel: sin(theta) ~ 0, lerp is exact to rounding
    r = qa * (1.0 - u) + qb * static_cast<double>(u);
  } else {
    const double theta = std::acos(d);
    const double s = std::sin(theta);
    r = qa * (std::sin((1.0 - u) * theta) / s) + qb * (std::sin(u * theta) / s);
  }
  return glm::quat(glm::normalize(r));
}

void sampleAnimation(const AnimationSampler& s, double t, bool isRotation, std::span<float> out) {
  const size_t keys = s.input.size();
  const size_t c = s.components;
  const bool cubic = s.interpolation == Interpolation::CubicSpline;
  const size_t stride = cubic ? 3 * c : c;
  const size_t valueAt = cubic ? c : 0;  // CUBICSPLINE keys: in-tangent, value, out-tangent
  const size_t n = std::min(c, out.size());
  auto copyKey = [&](size_t k) {
    for (size_t i = 0; i < n; ++i) out[i] = s.output[k * stride + valueAt + i];
  };
  if (keys == 1 || t <= s.input.front()) return copyKey(0);
  if (t >= s.input.back()) return copyKey(keys - 1);
  const size_t k = static_cast<size_t>(std::upper_bound(s.input.begin(), s.input.end(), t) - s.input.begin()) - 1;
  const double t0 = s.input[k], t1 = s.input[k + 1];
  const double h = t1 - t0;
  const double u = (t - t0) / h;
  const float* v0 = &s.output[k * stride + valueAt];
  const float* v1 = &s.output[(k + 1) * stride + valueAt];
  switch (s.interpolation) {
    case Interpolation::Step: return copyKey(k);
    case Interpolation::Linear:
      if (isRotation && n == 4) {
        const glm::quat q = slerpShortest(glm::quat(v0[3], v0[0], v0[1], v0[2]),
                                          glm::quat(v1[3], v1[0], v1[1], v1[2]), static_cast<float>(u));
        out[0] = q.x, out[1] = q.y, out[2] = q.z, out[3] = q.w;
        return;
      }
      for (size_t i = 0; i < n; ++i) out[i] = static_cast<float>(v0[i] + (v1[i] - v0[i]) * u);
      return;
    case Interpolation::CubicSpline: {
      const float* b0 = &s.output[k * stride + 2 * c];  // out-tangent of key k
      const float* a1 = &s.output[(k + 1) * stride];    // in-tangent of key k+1
      const double u2 = u * u, u3 = u2 * u;
      const double h00 = 2 * u3 - 3 * u2 + 1, h10 = u3 - 2 * u2 + u, h01 = -2 * u3 + 3 * u2, h11 = u3 - u2;
      double q[4] = {0, 0, 0, 0};
      for (size_t i = 0; i < n; ++i) {
        const double p = h00 * v0[i] + h10 * h * b0[i] + h01 * v1[i] + h11 * h * a1[i];
        if (isRotation && n == 4) q[i] = p;
        else out[i] = static_cast<float>(p);
      }
      if (isRotation && n == 4) {
        const glm::dquat r = glm::normalize(toQuat(q));
        out[0] = static_cast<float>(r.x), out[1] = static_cast<float>(r.y), out[2] = static_cast<float>(r.z),
        out[3] = static_cast<float>(r.w);
      }
      return;
    }
  }
}

glm::mat4 composeTrs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s) {
  glm::mat4 m = glm::mat4_cast(r);
  m[0] *= s.x;
  m[1] *= s.y;
  m[2] *= s.z;
  m[3] = glm::vec4(t, 1.0f);
  return m;
}

// Rest values, then every animation's channels at local(anim), then world matrices.
template <typename LocalTime>
void evaluateAt(const Scene& scene, Pose& pose, const LocalTime& local) {
  const size_t count = scene.nodes.size();
  for (size_t i = 0; i < count; ++i) {
    const Node& node = scene.nodes[i];
    pose.translation[i] = node.translation;
    pose.rotation[i] = node.rotation;
    pose.scale[i] = node.scale;
    std::vector<float>& w = pose.weights[i];
    const std::vector<float>& rest =
        !node.weights.empty() || node.mesh < 0 ? node.weights : scene.meshes[static_cast<size_t>(node.mesh)].weights;
    for (size_t k = 0; k < w.size(); ++k) w[k] = k < rest.size() ? rest[k] : 0.0f;
  }
  for (const Animation& anim : scene.animations) {
    const double lt = local(anim);
    for (const AnimationChannel& ch : anim.channels) {
      const AnimationSampler& s = anim.samplers[static_cast<size_t>(ch.sampler)];
      const size_t n = static_cast<size_t>(ch.node);
      switch (ch.path) {
        case AnimPath::Translation: sampleAnimation(s, lt, false, {&pose.translation[n].x, 3}); break;
        case AnimPath::Scale: sampleAnimation(s, lt, false, {&pose.scale[n].x, 3}); break;
        case AnimPath::Rotation: {
          float q[4];
          sampleAnimation(s, lt, true, q);
          pose.rotation[n] = glm::quat(q[3], q[0], q[1], q[2]);
          break;
        }
        case AnimPath::Weights: sampleAnimation(s, lt, false, pose.weights[n]); break;
      }
    }
  }
  for (int n : pose.order) {
    const size_t i = static_cast<size_t>(n);
    const Node& node = scene.nodes[i];
    pose.local[i] = node.hasMatrix ? node.matrix : composeTrs(pose.translation[i], pose.rotation[i], pose.scale[i]);
    pose.world[i] = node.parent >= 0 ? pose.world[static_cast<size_t>(node.parent)] * pose.local[i] : pose.local[i];
  }
}

void evaluatePose(const Scene& scene, double t, Pose& pose, AnimationClock clock) {
  evaluateAt(scene, pose, [&](const Animation& anim) { return localTime(anim, t, clock); });
}

void evaluatePreviousPose(const Scene& scene, double now, double dt, Pose& pose, AnimationClock clock) {
  if (clock != AnimationClock::Loop) return evaluatePose(scene, now - dt, pose, clock);
  evaluateAt(scene, pose, [&](const Animation& anim) { return std::max(localTime(anim, now, clock) - dt, 0.0); });
}


}  // namespace postfx::demo
