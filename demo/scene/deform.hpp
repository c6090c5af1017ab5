// Deformation on the CPU: a primitive's vertices under a pose, morph targets
// first, then skinning (the glTF order).
//
// Morphing: p = p0 + sum_k w_k * dp_k, n = n0 + sum_k w_k * dn_k (weights
// beyond the primitive's targets ignored, missing ones 0).
// Skinning: up to 4 influences per vertex, S = sum_i w_i * J[j_i] with the
// joint matrix J = world(joint) * inverseBind(joint). Skinned vertices land
// in world space (glTF ignores the skinned mesh node's own transform), so
// their draw's model matrix is the identity. Normals go through the inverse
// transpose of the (blended) matrix's upper 3x3 and are renormalised; a vertex
// whose weights sum to 0 is left where it is.
//
// Preconditions: the scene passed validateDeform(). No allocation when the
// output vectors and the scratch already have their sizes.
#pragma once

#include <glm/glm.hpp>

#include <span>
#include <vector>

#include "postfx/error.hpp"
#include "scene/animation.hpp"
#include "scene/scene_model.hpp"

namespace postfx::demo {

// Checks what deformation reads: every primitive's attribute counts (normals,
// uv0, joints/weights, each target's positions/normals match the positions),
// skins' joints (node indices in range) and inverse binds (one per joint),
// every skinned mesh node's vertices naming joints inside its skin, and a
// skinned node's mesh having joints and weights.
Status validateDeform(const Scene& scene);

// Joint matrices of `skin` under `world` (the pose's world matrices).
struct JointMatrices {
  std::vector<glm::mat4> joint;  // world(joint) * inverseBind
};
void computeJointMatrices(const Skin& skin, std::span<const glm::mat4> world, JointMatrices& out);

// One primitive deformed: `weights` the node's morph weights (may be empty),
// `joints` the skin's joint matrices or nullptr when the node is not skinned.
// Writes positions and unit normals (resized to the vertex count): object
// space without a skin, world space with one.
void deformPrimitive(const Primitive& prim, std::span<const float> weights, const JointMatrices* joints,
                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals);

// True when a primitive drawn by `node` changes with the pose (skinned or
// with morph targets).
bool isDeformed(const Node& node, const Primitive& prim);

}  // namespace postfx::demo
