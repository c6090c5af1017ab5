// The frame builder: from a loaded Scene to what the renderers draw.
//
// renderScene(): built once. One RenderMesh per glTF primitive with its
// bind-pose vertices (prevPosition = position); `dynamic` when the node that
// draws it deforms it (skinned, or the primitive has morph targets). A
// dynamic primitive drawn by several nodes gets one RenderMesh per node (each
// deforms differently); a static one is shared. Materials converted
// (emissive * strength, extras masks), plus a default material (white, not
// emissive) appended when some primitive has none; images copied.
//
// frame(time, dt): every frame is a pure function of (time, dt, options),
// never of the frames before it: the pose is evaluated at `time` and at
// `time - dt`, giving model / prevModel, dynamic vertices' position /
// prevPosition and the camera's view, proj / prevViewProj. Draws: one per
// primitive of every mesh node of the default scene, in hierarchy order
// (skinned draws have identity matrices: their vertices are in world space).
// With stillScene and stillCamera both times are 0, so model == prevModel,
// position == prevPosition and viewProjOf(proj, view) == prevViewProj
// bitwise: the renderer's velocity is exactly zero.
//
// Steady state: frame(..., out) allocates nothing once `out` has been filled
// by a previous call (its vectors are reused).
#pragma once

#include <glm/glm.hpp>

#include <cstdint>
#include <vector>

#include "postfx/error.hpp"
#include "render/render_types.hpp"
#include "scene/animation.hpp"
#include "scene/camera.hpp"
#include "scene/deform.hpp"
#include "scene/scene_model.hpp"

namespace postfx::demo {

struct FrameOptions {
  float aspect = 16.0f / 9.0f;  // viewport width / height
  bool stillScene = false;      // animations frozen at t = 0 (both times)
  bool stillCamera = false;     // camera frozen at t = 0 (both times)
  AnimationClock clock = AnimationClock::Loop;
  ShadingParams shading;
  glm::vec3 lightDirWorld{0.4f, 0.8f, 0.45f};  // toward the light, world space (normalised here)
  glm::vec3 lightColor{1.0f};
  glm::vec4 sky{0.35f, 0.5f, 0.8f, 0.0f};
};

// world -> clip as the renderers must compute it (proj * view), in one place
// so that a still camera's viewProj and prevViewProj are the same bits.
glm::mat4 viewProjOf(const glm::mat4& proj, const glm::mat4& view);

class FrameBuilder {
 public:
  // Validates the scene (hierarchy, animations, deformation inputs, cameras,
  // materials, indices) and builds the RenderScene. `scene` must outlive the
  // builder.
  static Result<FrameBuilder> create(const Scene& scene);

  const RenderScene& renderScene() const { return render_; }

  // The frame at `time` with the previous one at `time - dt` (seconds).
  void frame(double time, double dt, const FrameOptions& options, FrameDesc& out);
  FrameDesc frame(double time, double dt, const FrameOptions& options);

  // The node whose camera is used, or -1 for the framing camera.
  int cameraNode() const { return cameraNode_; }

 private:
  struct Instance {  // one draw: a primitive of a mesh node
    uint32_t renderMesh = 0;
    int node = -1;
    uint32_t mesh = 0, primitive = 0;
    bool dynamic = false, skinned = false;
  };

  FrameBuilder() = default;
  void buildMeshes();
  void buildMaterials();
  void writeDynamic(const Instance& inst, FrameDesc& out);
  // The camera at time t: the scene pose's when t is the scene's time, else
  // one evaluated into scratch.
  // backDt > 0: t is a previous frame's time (t + backDt - backDt), evaluated
  // without wrapping a loop (evaluatePreviousPose).
  CameraPose cameraAt(double t, const Pose& scenePose, double sceneT, Pose& scratch, const FrameOptions& options,
                      double backDt = 0.0);

  const Scene* scene_ = nullptr;
  RenderScene render_;
  std::vector<Instance> instances_;
  int cameraNode_ = -1;
  CameraPose framing_;  // view and planes of the framing camera (proj rebuilt per aspect)
  Pose now_, prev_, cameraNow_, cameraPrev_;
  JointMatrices jointsNow_, jointsPrev_;
  std::vector<glm::vec3> positionsNow_, normalsNow_, positionsPrev_, normalsPrev_;
};

}  // namespace postfx::demo
