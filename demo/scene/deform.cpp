#include "scene/deform.hpp"

#include <algorithm>
#include <string>

namespace postfx::demo {
namespace {

Error invalid(const Scene& scene, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument,
                   (scene.path.empty() ? std::string("scene") : "'" + scene.path + "'") + ": " + what);
}

std::string primName(const Scene& scene, size_t m, size_t p) {
  const std::string& name = scene.meshes[m].name;
  return "mesh " + std::to_string(m) + (name.empty() ? "" : " '" + name + "'") + " primitive " + std::to_string(p);
}

// The inverse transpose of m's upper 3x3 up to the positive factor |det|:
// the cofactor matrix (columns c1 x c2, c2 x c0, c0 x c1) times sign(det).
// Enough for normals, which are renormalised, and defined for any matrix.
glm::mat3 normalMatrix(const glm::mat4& m) {
  const glm::vec3 c0(m[0]), c1(m[1]), c2(m[2]);
  glm::mat3 cof(glm::cross(c1, c2), glm::cross(c2, c0), glm::cross(c0, c1));
  if (glm::dot(c0, cof[0]) < 0.0f) cof = -cof;  // det = c0 . (c1 x c2)
  return cof;
}

glm::vec3 unitOr(const glm::vec3& v, const glm::vec3& fallback) {
  const float len2 = glm::dot(v, v);
  return len2 > 0.0f ? v / std::sqrt(len2) : fallback;
}

}  // namespace

Status validateDeform(const Scene& scene) {
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    for (size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
      const Primitive& prim = scene.meshes[m].primitives[p];
      const size_t n = prim.positions.size();
      const std::string at = primName(scene, m, p);
      auto countError = [&](const char* what, size_t got) {
        return invalid(scene, at + ": " + std::to_string(got) + " " + what + " for " + std::to_string(n) + " positions");
      };
      if (prim.normals.size() != n) return countError("normals", prim.normals.size());
      if (prim.uv0.size() != n) return countError("uv0", prim.uv0.size());
      if (prim.joints.size() != prim.weights.size() || (!prim.joints.empty() && prim.joints.size() != n))
        return invalid(scene, at + ": " + std::to_string(prim.joints.size()) + " joints and " +
                                  std::to_string(prim.weights.size()) + " weights for " + std::to_string(n) +
                                  " positions");
      for (size_t t = 0; t < prim.targets.size(); ++t) {
        if (prim.targets[t].positions.size() != n) return countError("target positions", prim.targets[t].positions.size());
        if (prim.targets[t].normals.size() != n) return countError("target normals", prim.targets[t].normals.size());
      }
    }
  }
  for (size_t s = 0; s < scene.skins.size(); ++s) {
    const Skin& skin = scene.skins[s];
    for (int j : skin.joints)
      if (j < 0 || j >= static_cast<int>(scene.nodes.size()))
        return invalid(scene, "skin " + std::to_string(s) + ": joint node " + std::to_string(j) + " out of range");
    if (skin.inverseBind.size() != skin.joints.size())
      return invalid(scene, "skin " + std::to_string(s) + ": " + std::to_string(skin.inverseBind.size()) +
                                " inverse bind matrices for " + std::to_string(skin.joints.size()) + " joints");
  }
  for (size_t i = 0; i < scene.nodes.size(); ++i) {
    const Node& node = scene.nodes[i];
    if (node.skin < 0 || node.mesh < 0) continue;
    if (node.skin >= static_cast<int>(scene.skins.size()) || node.mesh >= static_cast<int>(scene.meshes.size()))
      return invalid(scene, "node " + std::to_string(i) + ": skin or mesh out of range");
    const size_t jointCount = scene.skins[static_cast<size_t>(node.skin)].joints.size();
    const Mesh& mesh = scene.meshes[static_cast<size_t>(node.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const Primitive& prim = mesh.primitives[p];
      if (prim.joints.empty())
        return invalid(scene, "node " + std::to_string(i) + " is skinned but " +
                                  primName(scene, static_cast<size_t>(node.mesh), p) + " has no JOINTS_0/WEIGHTS_0");
      for (size_t v = 0; v < prim.joints.size(); ++v)
        for (int k = 0; k < 4; ++k)
          if (prim.weights[v][k] != 0.0f && prim.joints[v][k] >= jointCount)
            return invalid(scene, primName(scene, static_cast<size_t>(node.mesh), p) + " vertex " + std::to_string(v) +
                                      ": joint " + std::to_string(prim.joints[v][k]) + " outside skin " +
                                      std::to_string(node.skin) + " (" + std::to_string(jointCount) + " joints)");
    }
  }
  return okStatus();
}

void computeJointMatrices(const Skin& skin, std::span<const glm::mat4> world, JointMatrices& out) {
  out.joint.resize(skin.joints.size());
  for (size_t j = 0; j < skin.joints.size(); ++j)
    out.joint[j] = world[static_cast<size_t>(skin.joints[j])] * skin.inverseBind[j];
}

bool isDeformed(const Node& node, const Primitive& prim) {
  return (node.skin >= 0 && !prim.joints.empty()) || !prim.targets.empty();
}

void deformPrimitive(const Primitive& prim, std::span<const float> weights, const JointMatrices* joints,
                     std::vector<glm::vec3>& positions, std::vector<glm::vec3>& normals) {
  const size_t n = prim.positions.size();
  positions.resize(n);
  normals.resize(n);
  const size_t targets = std::min(weights.size(), prim.targets.size());
  const bool skinned = joints != nullptr && !prim.joints.empty();
  for (size_t v = 0; v < n; ++v) {
    glm::vec3 p = prim.positions[v];
    glm::vec3 nrm = prim.normals[v];
    for (size_t k = 0; k < targets; ++k) {
      if (weights[k] == 0.0f) continue;
      p += weights[k] * prim.targets[k].positions[v];
      nrm += weights[k] * prim.targets[k].normals[v];
    }
    nrm = unitOr(nrm, prim.normals[v]);
    if (skinned) {
      const glm::vec4& w = prim.weights[v];
      const glm::u16vec4& j = prim.joints[v];
      glm::mat4 s(0.0f);
      float sum = 0.0f;
      for (int i = 0; i < 4; ++i) {
        if (w[i] == 0.0f) continue;  // unused influence: its joint index may be anything
        s += w[i] * joints->joint[j[i]];
        sum += w[i];
      }
      if (sum > 0.0f) {
        p = glm::vec3(s * glm::vec4(p, 1.0f));
        nrm = unitOr(normalMatrix(s) * nrm, nrm);
      }
    }
    positions[v] = p;
    normals[v] = nrm;
  }
}

}  // namespace postfx::demo
