#include "scene_gen/bundled_scene.hpp"

#include <glm/gtc/matrix_transform.hpp>
#include <glm/gtc/quaternion.hpp>

#include <cmath>
#include <fstream>
#include <system_error>

#include "scene_gen/bundled_scene_spec.hpp"
#include "scene_gen/gltf_writer.hpp"
#include "scene_gen/meshes.hpp"
#include "scene_gen/textures.hpp"

namespace postfx::demo::scene_gen {
namespace {

namespace spec = postfx::demo::bundled;

glm::vec3 vec3(const spec::Vec3& v) { return glm::vec3(float(v[0]), float(v[1]), float(v[2])); }
Json json3(const spec::Vec3& v) { return Json::array({v[0], v[1], v[2]}); }
Json jsonQuat(const glm::dquat& q) { return Json::array({q.x, q.y, q.z, q.w}); }  // glTF order x, y, z, w

glm::dquat aboutAxis(double angle, glm::dvec3 axis) { return glm::angleAxis(angle, axis); }
glm::dquat cameraRotation(double yaw) {
  return aboutAxis(yaw, {0, 1, 0}) * aboutAxis(spec::kCameraPitch, {1, 0, 0});
}

// --- materials -----------------------------------------------------------------
struct MaterialDesc {
  const char* name;
  glm::dvec4 baseColor;
  double roughness = 0.6;
  glm::dvec3 emissive{0.0};
  double emissiveStrength = 1.0;  // > 1 writes KHR_materials_emissive_strength
  const char* maskName = nullptr; // extras {"postfx": {maskName: maskValue}}
  double maskValue = 0.0;
  int baseColorTexture = -1;
};

int addMaterial(GltfWriter& w, const MaterialDesc& d) {
  Json pbr{{"baseColorFactor", Json::array({d.baseColor.r, d.baseColor.g, d.baseColor.b, d.baseColor.a})},
           {"metallicFactor", 0.0},
           {"roughnessFactor", d.roughness}};
  if (d.baseColorTexture >= 0) pbr["baseColorTexture"] = Json{{"index", d.baseColorTexture}};
  Json m{{"name", d.name}, {"pbrMetallicRoughness", std::move(pbr)}};
  if (d.emissive != glm::dvec3(0.0)) m["emissiveFactor"] = Json::array({d.emissive.r, d.emissive.g, d.emissive.b});
  if (d.emissiveStrength != 1.0)
    m["extensions"] = Json{{"KHR_materials_emissive_strength", Json{{"emissiveStrength", d.emissiveStrength}}}};
  if (d.maskName) m["extras"] = Json{{"postfx", Json{{d.maskName, d.maskValue}}}};
  return w.append("materials", std::move(m));
}

// --- meshes and nodes -----------------------------------------------------------
int addMesh(GltfWriter& w, const char* name, const MeshData& mesh, int material) {
  Json attributes{{"POSITION", w.addVec3(mesh.positions, BufferTarget::ArrayBuffer, true)},
                  {"NORMAL", w.addVec3(mesh.normals, BufferTarget::ArrayBuffer, false)},
                  {"TEXCOORD_0", w.addVec2(mesh.uv0, BufferTarget::ArrayBuffer)}};
  if (!mesh.joints.empty()) {
    attributes["JOINTS_0"] = w.addJoints(mesh.joints);
    attributes["WEIGHTS_0"] = w.addVec4(mesh.weights, BufferTarget::ArrayBuffer);
  }
  Json primitive{{"attributes", std::move(attributes)},
                 {"indices", w.addIndices(mesh.indices)},
                 {"material", material},
                 {"mode", 4}};
  Json out{{"name", name}};
  if (!mesh.targets.empty()) {
    Json targets = Json::array(), weights = Json::array();
    for (const MorphTargetData& t : mesh.targets) {
      targets.push_back(Json{{"POSITION", w.addVec3(t.positions, BufferTarget::ArrayBuffer, true)},
                             {"NORMAL", w.addVec3(t.normals, BufferTarget::ArrayBuffer, false)}});
      weights.push_back(0.0);
    }
    primitive["targets"] = std::move(targets);
    out["weights"] = std::move(weights);
  }
  out["primitives"] = Json::array({std::move(primitive)});
  return w.append("meshes", std::move(out));
}

int addNode(GltfWriter& w, Json node) { return w.append("nodes", std::move(node)); }

int addMeshNode(GltfWriter& w, const char* name, const MeshData& mesh, const MaterialDesc& material,
                const spec::Vec3& translation, size_t& triangles) {
  triangles += mesh.triangleCount();
  const int m = addMesh(w, name, mesh, addMaterial(w, material));
  return addNode(w, Json{{"name", name}, {"mesh", m}, {"translation", json3(translation)}});
}

// --- animation ------------------------------------------------------------------
struct AnimationBuilder {
  GltfWriter& w;
  Json samplers = Json::array();
  Json channels = Json::array();

  // values: per key `components` floats (x3 for CUBICSPLINE: in-tangent, value, out-tangent).
  void channel(int node, const char* path, const std::vector<float>& times, const std::vector<float>& values,
               int components, const char* interpolation) {
    const int input = w.addFloatAccessor(times, 1, BufferTarget::None, true);
    const int output = w.addFloatAccessor(values, components, BufferTarget::None, false);
    samplers.push_back(Json{{"input", input}, {"interpolation", interpolation}, {"output", output}});
    channels.push_back(Json{{"sampler", samplers.size() - 1}, {"target", Json{{"node", node}, {"path", path}}}});
  }
};

void pushQuat(std::vector<float>& out, const glm::dquat& q) {
  out.insert(out.end(), {float(q.x), float(q.y), float(q.z), float(q.w)});
}
void pushVec3(std::vector<float>& out, const spec::Vec3& v) {
  out.insert(out.end(), {float(v[0]), float(v[1]), float(v[2])});
}

std::vector<float> evenTimes(size_t count) {
  std::vector<float> t;
  for (size_t k = 0; k < count; ++k) t.push_back(float(spec::kDuration * double(k) / double(count - 1)));
  return t;
}

// The tentacle joint j's bend angle about +Z and its time derivative.
double bendAngle(size_t j, double t) {
  return spec::kTentacleBendAmplitude * std::sin(2.0 * spec::kPi * t / spec::kDuration + spec::kTentacleBendPhase[j]);
}
double bendRate(size_t j, double t) {
  const double omega = 2.0 * spec::kPi / spec::kDuration;
  return spec::kTentacleBendAmplitude * omega * std::cos(omega * t + spec::kTentacleBendPhase[j]);
}

// --- the tentacle: skinned column + joint chain ----------------------------------
// Returns the root nodes it adds (the mesh node and the rig).
std::vector<int> addTentacle(GltfWriter& w, size_t& triangles, AnimationBuilder& anim) {
  const float bone = float(spec::kTentacleBoneLength);
  MeshData column = makeCylinder(float(spec::kTentacleRadius), float(spec::kTentacleHeight),
                                 uint32_t(spec::kTentacleSides), uint32_t(spec::kTentacleRings));
  skinColumn(column, uint32_t(spec::kTentacleJoints.size()), bone);
  // Bind pose in world space (the skinned node's own transform is ignored).
  const glm::vec3 rigPos = vec3(spec::kTentaclePosition);
  for (glm::vec3& p : column.positions) p += rigPos;
  triangles += column.triangleCount();

  const int material = addMaterial(w, {.name = "tentacle", .baseColor = {0.2, 0.7, 0.35, 1.0}, .roughness = 0.45});
  const int mesh = addMesh(w, spec::kTentacle, column, material);
  const int rig = addNode(w, Json{{"name", spec::kTentacleRig}, {"translation", json3(spec::kTentaclePosition)}});
  std::vector<int> joints;
  std::vector<glm::mat4> inverseBind;
  for (size_t j = 0; j < spec::kTentacleJoints.size(); ++j) {
    const glm::dquat rest = aboutAxis(bendAngle(j, 0.0), {0, 0, 1});
    joints.push_back(addNode(w, Json{{"name", spec::kTentacleJoints[j]},
                                     {"translation", Json::array({0.0, j == 0 ? 0.0 : double(bone), 0.0})},
                                     {"rotation", jsonQuat(rest)}}));
    // Bind pose: joints unrotated, joint j at rig + (0, j * bone, 0).
    inverseBind.push_back(glm::translate(glm::mat4(1.0f), -(rigPos + glm::vec3(0.0f, float(j) * bone, 0.0f))));
  }
  Json& nodes = w.document()["nodes"];
  nodes[size_t(rig)]["children"] = Json::array({joints[0]});
  for (size_t j = 0; j + 1 < joints.size(); ++j) nodes[size_t(joints[j])]["children"] = Json::array({joints[j + 1]});

  const int skin = w.append("skins", Json{{"name", spec::kTentacle},
                                          {"inverseBindMatrices", w.addMat4(inverseBind)},
                                          {"joints", joints},
                                          {"skeleton", joints[0]}});
  const int node = addNode(w, Json{{"name", spec::kTentacle}, {"mesh", mesh}, {"skin", skin}});

  // CUBICSPLINE rotation keys about +Z: value q(theta), tangents dq/dt (per second).
  const std::vector<float> times = evenTimes(spec::kTentacleKeyCount);
  for (size_t j = 0; j < joints.size(); ++j) {
    std::vector<float> values;
    for (float tf : times) {
      const double t = tf, half = 0.5 * bendAngle(j, t), halfRate = 0.5 * bendRate(j, t);
      const glm::dquat tangent(-std::sin(half) * halfRate, 0.0, 0.0, std::cos(half) * halfRate);  // w, x, y, z
      const glm::dquat value = aboutAxis(2.0 * half, {0, 0, 1});
      pushQuat(values, tangent);
      pushQuat(values, value);
      pushQuat(values, tangent);
    }
    anim.channel(joints[j], "rotation", times, values, 4, "CUBICSPLINE");
  }
  return {node, rig};
}

// --- the blob: morphed sphere, LINEAR weights -------------------------------------
int addBlob(GltfWriter& w, size_t& triangles, AnimationBuilder& anim) {
  MeshData sphere = makeSphere(float(spec::kBlobRadius), 32, 16);
  addStretchTargets(sphere, float(spec::kBlobStretchY), float(spec::kBlobBulgeXZ));
  const int node = addMeshNode(w, spec::kBlob, sphere, {.name = "blob", .baseColor = {0.6, 0.25, 0.75, 1.0}},
                               spec::kBlobPosition, triangles);
  std::vector<float> times, weights;
  for (size_t k = 0; k < spec::kBlobWeightKeyTimes.size(); ++k) {
    times.push_back(float(spec::kBlobWeightKeyTimes[k]));
    for (double v : spec::kBlobWeightKeys[k]) weights.push_back(float(v));
  }
  anim.channel(node, "weights", times, weights, 1, "LINEAR");
  return node;
}

int addCamera(GltfWriter& w, AnimationBuilder& anim) {
  const int camera = w.append("cameras", Json{{"name", spec::kCamera},
                                              {"type", "perspective"},
                                              {"perspective", Json{{"yfov", spec::kCameraYfov},
                                                                   {"znear", spec::kCameraZnear},
                                                                   {"zfar", spec::kCameraZfar}}}});
  const int node = addNode(w, Json{{"name", spec::kCamera},
                                   {"camera", camera},
                                   {"translation", json3(spec::kCameraPositions[0])},
                                   {"rotation", jsonQuat(cameraRotation(spec::kCameraYaw[0]))}});
  const std::vector<float> times = {float(spec::kCameraKeyTimes[0]), float(spec::kCameraKeyTimes[1])};
  std::vector<float> positions, rotations;
  for (size_t k = 0; k < 2; ++k) {
    pushVec3(positions, spec::kCameraPositions[k]);
    pushQuat(rotations, cameraRotation(spec::kCameraYaw[k]));
  }
  anim.channel(node, "translation", times, positions, 3, "LINEAR");
  anim.channel(node, "rotation", times, rotations, 4, "LINEAR");
  return node;
}

int addGroundTexture(GltfWriter& w) {
  const uint32_t size = uint32_t(spec::kGroundTextureSize);
  const int image = w.addImage(encodePng(size, size, makeBrickAlbedo(size)), "image/png", "ground_bricks");
  // LINEAR magnification, LINEAR_MIPMAP_LINEAR minification, REPEAT both ways.
  const int sampler = w.append("samplers", Json{{"magFilter", 9729}, {"minFilter", 9987},
                                                {"wrapS", 10497}, {"wrapT", 10497}});
  return w.append("textures", Json{{"sampler", sampler}, {"source", image}});
}

// The moving objects: mover (LINEAR translation), spinner (LINEAR rotation),
// lamp (STEP scale).
void addMovers(GltfWriter& w, std::vector<int>& roots, size_t& tris, AnimationBuilder& anim) {
  const float s = float(spec::kMoverSize);
  const int mover = addMeshNode(w, spec::kMover, makeBox({s, s, s}),
                                {.name = "mover", .baseColor = {0.8, 0.15, 0.1, 1.0}, .roughness = 0.5},
                                spec::kMoverStart, tris);
  std::vector<float> moverKeys;
  pushVec3(moverKeys, spec::kMoverStart);
  pushVec3(moverKeys, spec::kMoverEnd);
  anim.channel(mover, "translation", {0.0f, float(spec::kDuration)}, moverKeys, 3, "LINEAR");

  const float t = float(spec::kSpinnerThickness), bar = float(spec::kSpinnerBarLength);
  const float stem = float(spec::kSpinnerStemLength);
  MeshData spinnerMesh = makeBox({bar, t, t});
  appendTransformed(spinnerMesh, makeBox({t, t, stem}, {0.0f, 0.0f, 0.5f * (t + stem)}), glm::mat4(1.0f));
  const int spinner = addMeshNode(w, spec::kSpinner, spinnerMesh,
                                  {.name = "spinner", .baseColor = {0.15, 0.35, 0.85, 1.0}},
                                  spec::kSpinnerPosition, tris);
  std::vector<float> spinTimes, spinKeys;
  for (size_t k = 0; k < spec::kSpinKeyCount; ++k) {
    const double time = spec::kSpinKeyStep * double(k);
    spinTimes.push_back(float(time));
    pushQuat(spinKeys, aboutAxis(spec::kSpinRate * time, {0, 1, 0}));
  }
  anim.channel(spinner, "rotation", spinTimes, spinKeys, 4, "LINEAR");

  const int lamp = addMeshNode(w, spec::kLamp, makeSphere(float(spec::kLampRadius), 16, 8),
                               {.name = "lamp", .baseColor = {1.0, 0.9, 0.7, 1.0}, .emissive = {1.0, 1.0, 1.0},
                                .emissiveStrength = spec::kLampEmissiveStrength},
                               spec::kLampPosition, tris);
  std::vector<float> lampTimes, lampScales;
  for (size_t k = 0; k < spec::kLampScaleKeys.size(); ++k) {
    lampTimes.push_back(float(spec::kLampScaleKeyTimes[k]));
    const double v = spec::kLampScaleKeys[k];
    pushVec3(lampScales, {v, v, v});
  }
  anim.channel(lamp, "scale", lampTimes, lampScales, 3, "STEP");
  roots.insert(roots.end(), {mover, spinner, lamp});
}

// The static objects: ground, depth-of-field pair, mask surfaces.
void addStatics(GltfWriter& w, std::vector<int>& roots, size_t& tris) {
  const int groundTexture = addGroundTexture(w);
  roots.push_back(addMeshNode(w, spec::kGround,
                              makePlane(float(spec::kGroundSize), uint32_t(spec::kGroundSubdivisions),
                                        float(spec::kGroundUvRepeat)),
                              {.name = "ground", .baseColor = {1.0, 1.0, 1.0, 1.0}, .roughness = 0.9,
                               .baseColorTexture = groundTexture},
                              spec::kGroundCenter, tris));
  roots.push_back(addMeshNode(w, spec::kNearPost,
                              makeCylinder(float(spec::kNearPostRadius), float(spec::kNearPostHeight), 16, 1),
                              {.name = "near_post", .baseColor = {0.85, 0.7, 0.2, 1.0}}, spec::kNearPostPosition,
                              tris));
  const glm::vec3 tower = vec3(spec::kFarTowerSize);
  roots.push_back(addMeshNode(w, spec::kFarTower, makeBox(tower, {0.0f, 0.5f * tower.y, 0.0f}),
                              {.name = "far_tower", .baseColor = {0.55, 0.58, 0.62, 1.0}}, spec::kFarTowerPosition,
                              tris));
  const glm::vec3 plate = vec3(spec::kHotPlateSize);
  roots.push_back(addMeshNode(w, spec::kHotPlate, makeBox(plate, {0.0f, 0.5f * plate.y, 0.0f}),
                              {.name = "hot_plate", .baseColor = {0.3, 0.08, 0.05, 1.0}, .roughness = 0.4,
                               .maskName = "heat", .maskValue = spec::kHotPlateHeat},
                              spec::kHotPlatePosition, tris));
  roots.push_back(addMeshNode(w, spec::kGlassOrb, makeSphere(float(spec::kGlassOrbRadius), 32, 16),
                              {.name = "glass_orb", .baseColor = {0.7, 0.85, 1.0, 1.0}, .roughness = 0.05,
                               .maskName = "glass", .maskValue = spec::kGlassOrbGlass},
                              spec::kGlassOrbPosition, tris));
  roots.push_back(addMeshNode(w, spec::kFirePit,
                              makeCone(float(spec::kFirePitRadius), float(spec::kFirePitHeight), 16),
                              {.name = "fire_pit", .baseColor = {0.25, 0.12, 0.05, 1.0}, .emissive = {1.0, 0.45, 0.1},
                               .emissiveStrength = spec::kFirePitEmissiveStrength, .maskName = "fire",
                               .maskValue = spec::kFirePitFire},
                              spec::kFirePitPosition, tris));
}

bool writeFile(const std::filesystem::path& path, const void* data, size_t size, std::string& error) {
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  if (out) out.write(static_cast<const char*>(data), std::streamsize(size));
  if (out) out.close();
  if (!out) error = "cannot write '" + path.string() + "'";
  return bool(out);
}

}  // namespace

BundledSceneFiles buildBundledScene() {
  GltfWriter w;
  w.document()["extensionsUsed"] = Json::array({"KHR_materials_emissive_strength"});
  AnimationBuilder anim{w};
  std::vector<int> roots;
  size_t triangles = 0;
  addStatics(w, roots, triangles);
  addMovers(w, roots, triangles, anim);
  for (int node : addTentacle(w, triangles, anim)) roots.push_back(node);
  roots.push_back(addBlob(w, triangles, anim));
  roots.push_back(addCamera(w, anim));
  w.append("animations", Json{{"name", spec::kAnimationName},
                              {"channels", std::move(anim.channels)},
                              {"samplers", std::move(anim.samplers)}});
  w.document()["scene"] = 0;
  w.append("scenes", Json{{"name", "postfx_demo"}, {"nodes", roots}});

  BundledSceneFiles files;
  files.gltf = w.gltfText(spec::kBinFile);
  files.bin = w.binary();
  files.glb = w.glb();
  files.triangleCount = triangles;
  return files;
}

std::string writeBundledScene(const BundledSceneFiles& files, const std::filesystem::path& outDir) {
  std::error_code ec;
  std::filesystem::create_directories(outDir, ec);
  if (ec) return "cannot create the output folder '" + outDir.string() + "': " + ec.message();
  std::string error;
  if (writeFile(outDir / spec::kGltfFile, files.gltf.data(), files.gltf.size(), error) &&
      writeFile(outDir / spec::kBinFile, files.bin.data(), files.bin.size(), error) &&
      writeFile(outDir / spec::kGlbFile, files.glb.data(), files.glb.size(), error))
    return {};
  return error;
}

}  // namespace postfx::demo::scene_gen
