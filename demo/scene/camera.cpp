#include "scene/camera.hpp"

#include <glm/gtc/matrix_transform.hpp>

#include <algorithm>
#include <cmath>
#include <string>

#include "scene/deform.hpp"

namespace postfx::demo {

glm::mat4 perspectiveProjection(float yfov, float aspect, float znear, float zfar) {
  // x_c = x / (aspect tan), y_c = -y / tan (the flip), w_c = -z = d, and
  // z_c = A z + B with z_ndc(d = znear) = 0, z_ndc(d = zfar) = 1:
  // A = f / (n - f), B = n f / (n - f); as f -> infinity A = -1, B = -n.
  const float t = std::tan(0.5f * yfov);
  glm::mat4 m(0.0f);
  m[0][0] = 1.0f / (aspect * t);
  m[1][1] = -1.0f / t;
  m[2][3] = -1.0f;
  if (zfar > 0.0f) {
    m[2][2] = zfar / (znear - zfar);
    m[3][2] = znear * zfar / (znear - zfar);
  } else {
    m[2][2] = -1.0f;
    m[3][2] = -znear;
  }
  return m;
}

glm::mat4 orthographicProjection(float xmag, float ymag, float znear, float zfar) {
  // z_ndc = (d - n) / (f - n) with d = -z; w = 1.
  glm::mat4 m(1.0f);
  m[0][0] = 1.0f / xmag;
  m[1][1] = -1.0f / ymag;
  m[2][2] = -1.0f / (zfar - znear);
  m[3][2] = -znear / (zfar - znear);
  return m;
}

Status validateCameras(const Scene& scene) {
  for (size_t i = 0; i < scene.cameras.size(); ++i) {
    const Camera& c = scene.cameras[i];
    const std::string at = (scene.path.empty() ? std::string("scene") : "'" + scene.path + "'") + ": camera " +
                           std::to_string(i) + (c.name.empty() ? "" : " '" + c.name + "'") + ": ";
    auto bad = [&](const std::string& what) { return makeError(ErrorCode::InvalidArgument, at + what); };
    if (c.perspective) {
      if (!(c.yfov > 0.0f && c.yfov < 3.14159f)) return bad("yfov " + std::to_string(c.yfov) + " outside (0, pi)");
      if (!(c.aspectRatio >= 0.0f) || !std::isfinite(c.aspectRatio))
        return bad("aspectRatio " + std::to_string(c.aspectRatio) + " negative or not finite");
      if (!(c.znear > 0.0f)) return bad("znear " + std::to_string(c.znear) + " not > 0");
      if (!(c.zfar == 0.0f || c.zfar > c.znear))
        return bad("zfar " + std::to_string(c.zfar) + " neither 0 (infinite) nor > znear");
    } else {
      if (!(c.xmag != 0.0f && c.ymag != 0.0f) || !std::isfinite(c.xmag) || !std::isfinite(c.ymag))
        return bad("xmag/ymag must be finite and non-zero");
      if (!(c.znear >= 0.0f)) return bad("znear " + std::to_string(c.znear) + " negative");
      if (!(c.zfar > c.znear)) return bad("orthographic zfar " + std::to_string(c.zfar) + " not > znear");
    }
  }
  return okStatus();
}

int findCameraNode(const Scene& scene) {
  std::vector<int> stack(scene.roots.rbegin(), scene.roots.rend());
  while (!stack.empty()) {
    const int n = stack.back();
    stack.pop_back();
    const Node& node = scene.nodes[static_cast<size_t>(n)];
    if (node.camera >= 0) return n;
    for (auto it = node.children.rbegin(); it != node.children.rend(); ++it) stack.push_back(*it);
  }
  return -1;
}

CameraPose cameraForNode(const Scene& scene, int node, const Pose& pose, float aspect) {
  const glm::mat4& w = pose.world[static_cast<size_t>(node)];
  // Scale removed: Gram-Schmidt on the x and y axes, z = x cross y (right-handed).
  const glm::vec3 x = glm::normalize(glm::vec3(w[0]));
  const glm::vec3 y = glm::normalize(glm::vec3(w[1]) - glm::dot(glm::vec3(w[1]), x) * x);
  const glm::vec3 z = glm::cross(x, y);
  const glm::vec3 t(w[3]);
  CameraPose out;
  // view = inverse([x y z t]) = [R^T, -R^T t].
  out.view = glm::mat4(glm::vec4(x.x, y.x, z.x, 0.0f), glm::vec4(x.y, y.y, z.y, 0.0f),
                       glm::vec4(x.z, y.z, z.z, 0.0f), glm::vec4(-glm::dot(x, t), -glm::dot(y, t), -glm::dot(z, t), 1.0f));
  const Camera& c = scene.cameras[static_cast<size_t>(scene.nodes[static_cast<size_t>(node)].camera)];
  out.znear = c.znear;
  out.zfar = c.zfar;
  out.proj = c.perspective ? perspectiveProjection(c.yfov, c.aspectRatio > 0.0f ? c.aspectRatio : aspect, c.znear, c.zfar)
                           : orthographicProjection(c.xmag, c.ymag, c.znear, c.zfar);
  return out;
}

void Bounds::add(const glm::vec3& p) {
  if (empty) {
    min = max = p;
    empty = false;
  } else {
    min = glm::min(min, p);
    max = glm::max(max, p);
  }
}

Bounds sceneBounds(const Scene& scene, const Pose& pose) {
  Bounds b;
  JointMatrices joints;
  std::vector<glm::vec3> positions, normals;
  for (size_t o = 0; o < pose.sceneNodeCount; ++o) {
    const size_t n = static_cast<size_t>(pose.order[o]);
    const Node& node = scene.nodes[n];
    if (node.mesh < 0) continue;
    if (node.skin >= 0) computeJointMatrices(scene.skins[static_cast<size_t>(node.skin)], pose.world, joints);
    for (const Primitive& prim : scene.meshes[static_cast<size_t>(node.mesh)].primitives) {
      const bool skinned = node.skin >= 0 && !prim.joints.empty();
      deformPrimitive(prim, pose.weights[n], skinned ? &joints : nullptr, positions, normals);
      for (const glm::vec3& p : positions) b.add(skinned ? p : glm::vec3(pose.world[n] * glm::vec4(p, 1.0f)));
    }
  }
  return b;
}

glm::vec3 framingDirection() {
  const float up = glm::radians(30.0f), around = glm::radians(20.0f);
  // +Z turned up about X by 30 degrees: (0, sin, cos); then about +Y by 20.
  return {std::sin(around) * std::cos(up), std::sin(up), std::cos(around) * std::cos(up)};
}

CameraPose framingCamera(const Bounds& bounds, float aspect, float yfov) {
  glm::vec3 centre(0.0f);
  float radius = 1.0f;
  if (!bounds.empty) {
    centre = 0.5f * (bounds.min + bounds.max);
    const float r = 0.5f * glm::length(bounds.max - bounds.min);
    if (r > 0.0f) radius = r;
  }
  const float half = std::min(0.5f * yfov, std::atan(aspect * std::tan(0.5f * yfov)));
  const float distance = radius / std::sin(half);
  CameraPose out;
  out.view = glm::lookAtRH(centre + framingDirection() * distance, centre, glm::vec3(0.0f, 1.0f, 0.0f));
  out.znear = 0.5f * (distance - radius);
  out.zfar = 2.0f * (distance + radius);
  out.proj = perspectiveProjection(yfov, aspect, out.znear, out.zfar);
  return out;
}

}  // namespace postfx::demo
