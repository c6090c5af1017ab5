// Animation: a Scene's node hierarchy posed at a time t. Every animation of
// the scene is evaluated at t (each on its own clock, see AnimationClock), its
// channels overwrite the animated nodes' local translation / rotation / scale
// and morph weights, and world matrices follow from the roots down.
//
// Sampling (glTF 2.0): the key interval k is the one with input[k] <= t <
// input[k+1]; times before the first key give the first key's value, times
// after the last give the last's.
//   LINEAR       vectors and weights: lerp; rotations: slerp along the
//                shortest arc (q and -q are the same rotation), normalised.
//   STEP         the value of key k.
//   CUBICSPLINE  Hermite between v_k and v_k+1 with the out-tangent b_k and
//                the in-tangent a_k+1 scaled by the key interval
//                (t_k+1 - t_k); rotations normalised afterwards.
// Nodes with a fixed matrix (Node::hasMatrix) keep it: glTF forbids animating
// them, so their TRS channels are ignored.
//
// Preconditions: the scene passed validateHierarchy() and validateAnimations() (indices in range,
// output sizes matching the key counts). evaluatePose() never allocates once
// the pose has been made by makePose() for the same scene.
#pragma once

#include <glm/glm.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "postfx/error.hpp"
#include "scene/scene_model.hpp"

namespace postfx::demo {

// How an animation's clock maps the scene time t to its own time.
enum class AnimationClock : uint8_t {
  Loop,   // t modulo the animation's duration (negative t wraps too); the default
  Clamp,  // t as is: before 0 the first keys, after the duration the last keys
};

// The hierarchy at one time. Indexed by node.
struct Pose {
  std::vector<glm::vec3> translation;
  std::vector<glm::quat> rotation;
  std::vector<glm::vec3> scale;
  // Morph weights per node: sized to the node's mesh's target count (empty
  // without a mesh); the node's weights, else the mesh's, when not animated.
  std::vector<std::vector<float>> weights;
  std::vector<glm::mat4> local;  // local transform (TRS composed, or the fixed matrix)
  std::vector<glm::mat4> world;  // parent's world * local
  // Nodes in parent-before-child order: depth-first from the default scene's
  // roots, then from any other parentless node (so every node gets a world).
  std::vector<int> order;
  // order[0, sceneNodeCount) are the default scene's nodes (the roots'
  // subtrees, depth-first, roots and children in file order).
  size_t sceneNodeCount = 0;
};

// Checks the hierarchy: root, parent and child indices in range, each child's
// parent naming it, no node reached twice, no cycle.
Status validateHierarchy(const Scene& scene);

// Checks every animation: sampler and node indices, at least one key, key
// times finite and strictly increasing, output sizes (keys * components, x3
// for CUBICSPLINE), components matching the path (3 T/S, 4 R, the node's
// morph target count for weights).
Status validateAnimations(const Scene& scene);

// A mesh's morph target count: the most targets any of its primitives has
// (and at least its default weights' count).
size_t morphTargetCount(const Mesh& mesh);

// A pose sized for `scene`, at rest (the nodes' own TRS and weights).
Pose makePose(const Scene& scene);

// Poses `scene` at time t (seconds) into `pose` (made by makePose for this
// scene): rest values, then every animation's channels, then world matrices.
void evaluatePose(const Scene& scene, double t, Pose& pose, AnimationClock clock = AnimationClock::Loop);

// The pose one frame before `now` (at now - dt) for velocity: like
// evaluatePose(now - dt), except that a looping animation is never wrapped
// across its loop point: its local time is max(local(now) - dt, 0). A loop's
// restart is a jump, not motion: the first frame after it sees the motion
// from the loop's start, never a teleport from the loop's end (which would
// smear the whole frame in a velocity blur).
void evaluatePreviousPose(const Scene& scene, double now, double dt, Pose& pose,
                          AnimationClock clock = AnimationClock::Loop);

// One sampler at time t (the animation's own clock) into out
// (sampler.components floats). Exposed for tests.
void sampleAnimation(const AnimationSampler& sampler, double t, bool isRotation, std::span<float> out);

// Spherical linear interpolation along the shortest arc, normalised.
glm::quat slerpShortest(const glm::quat& a, const glm::quat& b, float u);

// translate(T) * rotate(R) * scale(S).
glm::mat4 composeTrs(const glm::vec3& t, const glm::quat& r, const glm::vec3& s);

}  // namespace postfx::demo
