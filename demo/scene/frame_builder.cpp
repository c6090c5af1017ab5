#include "scene/frame_builder.hpp"

#include <string>

namespace postfx::demo {
namespace {

Error invalid(const Scene& scene, const std::string& what) {
  return makeError(ErrorCode::InvalidArgument,
                   (scene.path.empty() ? std::string("scene") : "'" + scene.path + "'") + ": " + what);
}

Status validateMaterialsAndIndices(const Scene& scene) {
  const int images = static_cast<int>(scene.images.size());
  for (size_t i = 0; i < scene.materials.size(); ++i) {
    const Material& m = scene.materials[i];
    const std::string at = "material " + std::to_string(i) + (m.name.empty() ? "" : " '" + m.name + "'");
    if (m.baseColorTexture < -1 || m.baseColorTexture >= images)
      return invalid(scene, at + ": base colour image " + std::to_string(m.baseColorTexture) + " out of range");
    if (m.emissiveTexture < -1 || m.emissiveTexture >= images)
      return invalid(scene, at + ": emissive image " + std::to_string(m.emissiveTexture) + " out of range");
  }
  for (size_t i = 0; i < scene.images.size(); ++i) {
    const ImageRgba8& img = scene.images[i];
    if (img.pixels.size() != size_t{img.width} * img.height * 4)
      return invalid(scene, "image " + std::to_string(i) + ": " + std::to_string(img.pixels.size()) + " bytes for " +
                                std::to_string(img.width) + "x" + std::to_string(img.height) + " RGBA8");
  }
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    for (size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
      const Primitive& prim = scene.meshes[m].primitives[p];
      const std::string at = "mesh " + std::to_string(m) + " primitive " + std::to_string(p);
      if (prim.material < -1 || prim.material >= static_cast<int>(scene.materials.size()))
        return invalid(scene, at + ": material " + std::to_string(prim.material) + " out of range");
      if (prim.indices.size() % 3 != 0)
        return invalid(scene, at + ": " + std::to_string(prim.indices.size()) + " indices, not a triangle list");
      for (uint32_t idx : prim.indices)
        if (idx >= prim.positions.size())
          return invalid(scene, at + ": index " + std::to_string(idx) + " >= vertex count " +
                                    std::to_string(prim.positions.size()));
    }
  }
  return okStatus();
}

RenderMesh bindPoseMesh(const Primitive& prim, uint32_t material, bool dynamic) {
  RenderMesh rm;
  rm.vertices.resize(prim.positions.size());
  for (size_t v = 0; v < prim.positions.size(); ++v)
    rm.vertices[v] = SceneVertex{prim.positions[v], prim.positions[v], prim.normals[v], prim.uv0[v]};
  rm.indices = prim.indices;
  rm.material = material;
  rm.dynamic = dynamic;
  return rm;
}

}  // namespace

glm::mat4 viewProjOf(const glm::mat4& proj, const glm::mat4& view) { return proj * view; }

Result<FrameBuilder> FrameBuilder::create(const Scene& scene) {
  POSTFX_TRY(validateHierarchy(scene));
  POSTFX_TRY(validateAnimations(scene));
  POSTFX_TRY(validateDeform(scene));
  POSTFX_TRY(validateCameras(scene));
  POSTFX_TRY(validateMaterialsAndIndices(scene));
  FrameBuilder fb;
  fb.scene_ = &scene;
  fb.now_ = makePose(scene);
  fb.prev_ = fb.now_;
  fb.cameraNow_ = fb.now_;
  fb.cameraPrev_ = fb.now_;
  fb.buildMaterials();
  fb.buildMeshes();
  fb.cameraNode_ = findCameraNode(scene);
  if (fb.cameraNode_ < 0) {
    evaluatePose(scene, 0.0, fb.now_);
    fb.framing_ = framingCamera(sceneBounds(scene, fb.now_), 1.0f);  // proj rebuilt per frame for the aspect
  }
  return fb;
}

void FrameBuilder::buildMaterials() {
  const Scene& scene = *scene_;
  for (const Material& m : scene.materials) {
    RenderMaterial rm;
    rm.baseColor = m.baseColorFactor;
    rm.emissive = m.emissiveFactor * m.emissiveStrength;
    rm.baseTexture = m.baseColorTexture;
    rm.emissiveTexture = m.emissiveTexture;
    rm.doubleSided = m.doubleSided;
    rm.masks = glm::vec4(m.heat, m.glass, m.fire, 0.0f);
    render_.materials.push_back(rm);
  }
  bool needsDefault = render_.materials.empty();
  for (const Mesh& mesh : scene.meshes)
    for (const Primitive& p : mesh.primitives) needsDefault = needsDefault || p.material < 0;
  if (needsDefault) render_.materials.push_back(RenderMaterial{});
  for (const ImageRgba8& img : scene.images) render_.images.push_back(RenderImage{img.width, img.height, img.pixels});
}

void FrameBuilder::buildMeshes() {
  const Scene& scene = *scene_;
  const uint32_t defaultMaterial = static_cast<uint32_t>(render_.materials.size() - 1);
  // One base RenderMesh per primitive; claimed by the first node drawing it.
  // Static users share a static base; a dynamic user that finds it claimed, or
  // a static user that finds it claimed dynamic, gets a RenderMesh of its own.
  enum class Use : uint8_t { None, Static, Dynamic };
  std::vector<std::vector<uint32_t>> base(scene.meshes.size()), staticCopy(scene.meshes.size());
  std::vector<std::vector<Use>> use(scene.meshes.size());
  for (size_t m = 0; m < scene.meshes.size(); ++m) {
    for (const Primitive& prim : scene.meshes[m].primitives) {
      const uint32_t mat = prim.material >= 0 ? static_cast<uint32_t>(prim.material) : defaultMaterial;
      base[m].push_back(static_cast<uint32_t>(render_.meshes.size()));
      render_.meshes.push_back(bindPoseMesh(prim, mat, false));
    }
    staticCopy[m].assign(scene.meshes[m].primitives.size(), UINT32_MAX);
    use[m].assign(scene.meshes[m].primitives.size(), Use::None);
  }
  for (size_t o = 0; o < now_.sceneNodeCount; ++o) {
    const int n = now_.order[o];
    const Node& node = scene.nodes[static_cast<size_t>(n)];
    if (node.mesh < 0) continue;
    const size_t m = static_cast<size_t>(node.mesh);
    for (size_t p = 0; p < scene.meshes[m].primitives.size(); ++p) {
      const Primitive& prim = scene.meshes[m].primitives[p];
      Instance inst;
      inst.node = n;
      inst.mesh = static_cast<uint32_t>(m);
      inst.primitive = static_cast<uint32_t>(p);
      inst.dynamic = isDeformed(node, prim);
      inst.skinned = node.skin >= 0 && !prim.joints.empty();
      const uint32_t mat = render_.meshes[base[m][p]].material;
      if (use[m][p] == Use::None || (!inst.dynamic && use[m][p] == Use::Static)) {
        inst.renderMesh = base[m][p];
        use[m][p] = inst.dynamic ? Use::Dynamic : Use::Static;
        render_.meshes[inst.renderMesh].dynamic = inst.dynamic;
      } else if (!inst.dynamic) {
        if (staticCopy[m][p] == UINT32_MAX) {
          staticCopy[m][p] = static_cast<uint32_t>(render_.meshes.size());
          render_.meshes.push_back(bindPoseMesh(prim, mat, false));
        }
        inst.renderMesh = staticCopy[m][p];
      } else {
        inst.renderMesh = static_cast<uint32_t>(render_.meshes.size());
        render_.meshes.push_back(bindPoseMesh(prim, mat, true));
      }
      instances_.push_back(inst);
    }
  }
}

void FrameBuilder::writeDynamic(const Instance& inst, FrameDesc& out) {
  const Scene& scene = *scene_;
  const Node& node = scene.nodes[static_cast<size_t>(inst.node)];
  const Primitive& prim = scene.meshes[inst.mesh].primitives[inst.primitive];
  const size_t n = static_cast<size_t>(inst.node);
  if (inst.skinned) {
    const Skin& skin = scene.skins[static_cast<size_t>(node.skin)];
    computeJointMatrices(skin, now_.world, jointsNow_);
    computeJointMatrices(skin, prev_.world, jointsPrev_);
  }
  deformPrimitive(prim, now_.weights[n], inst.skinned ? &jointsNow_ : nullptr, positionsNow_, normalsNow_);
  deformPrimitive(prim, prev_.weights[n], inst.skinned ? &jointsPrev_ : nullptr, positionsPrev_, normalsPrev_);
  std::vector<SceneVertex>& verts = out.dynamicVertices[inst.renderMesh];
  verts.resize(prim.positions.size());
  for (size_t v = 0; v < verts.size(); ++v)
    verts[v] = SceneVertex{positionsNow_[v], positionsPrev_[v], normalsNow_[v], prim.uv0[v]};
}

CameraPose FrameBuilder::cameraAt(double t, const Pose& scenePose, double sceneT, Pose& scratch,
                                  const FrameOptions& options, double backDt) {
  const float aspect = options.aspect;
  if (cameraNode_ < 0) {
    CameraPose c = framing_;
    c.proj = perspectiveProjection(kFramingYfov, aspect, c.znear, c.zfar);
    return c;
  }
  const Pose* pose = &scenePose;
  if (t != sceneT) {  // the camera runs on another clock (stillCamera without stillScene, or the reverse)
    if (backDt > 0.0) evaluatePreviousPose(*scene_, t + backDt, backDt, scratch, options.clock);
    else evaluatePose(*scene_, t, scratch, options.clock);
    pose = &scratch;
  }
  return cameraForNode(*scene_, cameraNode_, *pose, aspect);
}

void FrameBuilder::frame(double time, double dt, const FrameOptions& options, FrameDesc& out) {
  const double sceneNow = options.stillScene ? 0.0 : time, scenePrev = options.stillScene ? 0.0 : time - dt;
  const double cameraNowT = options.stillCamera ? 0.0 : time, cameraPrevT = options.stillCamera ? 0.0 : time - dt;
  evaluatePose(*scene_, sceneNow, now_, options.clock);
  if (options.stillScene) evaluatePose(*scene_, scenePrev, prev_, options.clock);
  else evaluatePreviousPose(*scene_, sceneNow, dt, prev_, options.clock);

  out.draws.clear();
  out.dynamicVertices.resize(render_.meshes.size());
  for (size_t i = 0; i < render_.meshes.size(); ++i)
    if (!render_.meshes[i].dynamic) out.dynamicVertices[i].clear();
  for (const Instance& inst : instances_) {
    DrawCall d;
    d.mesh = inst.renderMesh;
    if (!inst.skinned) {
      d.model = now_.world[static_cast<size_t>(inst.node)];
      d.prevModel = prev_.world[static_cast<size_t>(inst.node)];
    }
    out.draws.push_back(d);
    if (inst.dynamic) writeDynamic(inst, out);
  }

  const CameraPose cam = cameraAt(cameraNowT, now_, sceneNow, cameraNow_, options);
  const CameraPose prevCam =
      cameraAt(cameraPrevT, prev_, scenePrev, cameraPrev_, options, options.stillCamera ? 0.0 : dt);
  out.view = cam.view;
  out.proj = cam.proj;
  out.znear = cam.znear;
  out.zfar = cam.zfar;
  out.prevViewProj = viewProjOf(prevCam.proj, prevCam.view);

  const float len2 = glm::dot(options.lightDirWorld, options.lightDirWorld);
  const glm::vec3 l = len2 > 0.0f ? glm::vec3(cam.view * glm::vec4(options.lightDirWorld, 0.0f)) : glm::vec3(0, 0, 1);
  out.lightDirView = glm::normalize(l);
  out.lightColor = options.lightColor;
  out.sky = options.sky;
  out.shading = options.shading;
}

FrameDesc FrameBuilder::frame(double time, double dt, const FrameOptions& options) {
  FrameDesc out;
  frame(time, dt, options, out);
  return out;
}

}  // namespace postfx::demo
