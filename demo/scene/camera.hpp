// Cameras: view and projection for a pose, in the renderers' conventions
// (render/render_types.hpp): view space looks down -Z with +Y up; clip space
// is Vulkan's, NDC y = -1 on the top row (the y flip is inside `proj`) and
// NDC z in [0, 1] (0 at znear); clip w = the view depth d = -z_view for
// perspective projections.
//
// The scene's camera is the first node with a camera in the default scene's
// hierarchy, depth-first from the roots in order; its view is the inverse of
// its world matrix with scale removed (axes orthonormalised). A scene without
// one gets a framing camera: looking at the centre of the scene's world
// bounds at t = 0 from kFramingDirection, far enough that the bounding sphere
// fits the field of view both vertically and horizontally.
#pragma once

#include <glm/glm.hpp>

#include "postfx/error.hpp"
#include "scene/animation.hpp"
#include "scene/scene_model.hpp"

namespace postfx::demo {

struct CameraPose {
  glm::mat4 view{1.0f};  // world -> view (rigid)
  glm::mat4 proj{1.0f};  // view -> clip (Vulkan conventions)
  float znear = 0.1f;
  float zfar = 0.0f;     // 0: infinite (perspective only)
};

// Perspective: yfov radians in (0, pi), aspect = width / height > 0,
// 0 < znear, zfar > znear or 0 for an infinite far plane.
glm::mat4 perspectiveProjection(float yfov, float aspect, float znear, float zfar);
// Orthographic: half extents xmag, ymag != 0, 0 <= znear < zfar.
glm::mat4 orthographicProjection(float xmag, float ymag, float znear, float zfar);

// Checks every camera's parameters against the ranges above.
Status validateCameras(const Scene& scene);

// The first node with a camera, depth-first from scene.roots; -1 when none.
int findCameraNode(const Scene& scene);

// The camera of `node` under `pose`. `aspect` (width / height) is used when
// the camera states no aspect ratio.
CameraPose cameraForNode(const Scene& scene, int node, const Pose& pose, float aspect);

// Axis-aligned world bounds.
struct Bounds {
  glm::vec3 min{0.0f}, max{0.0f};
  bool empty = true;
  void add(const glm::vec3& p);
};

// World bounds of every primitive drawn by a mesh node of the default scene
// under `pose`: positions deformed (morph weights, skins) and through their
// node's world matrix (skinned ones are already in world space).
Bounds sceneBounds(const Scene& scene, const Pose& pose);

// Unit vector from the target toward the framing camera: +Z turned 30 degrees
// up, then 20 degrees around +Y.
glm::vec3 framingDirection();
constexpr float kFramingYfov = 0.7853982f;  // 45 degrees

// Looks at the bounds' centre from framingDirection(); distance so the
// bounding sphere fits the vertical and the horizontal field of view; near and
// far planes at half the sphere's nearest and twice its farthest distance
// (room for the animation to move). Empty bounds frame the unit sphere.
CameraPose framingCamera(const Bounds& bounds, float aspect, float yfov = kFramingYfov);

}  // namespace postfx::demo
