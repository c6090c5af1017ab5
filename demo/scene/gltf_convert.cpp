// Images, materials, nodes, cameras and skins: tinygltf's objects to the
// demo's model (indices already validated by validateDocument).
#include "scene/gltf_internal.hpp"

#include <glm/gtc/type_ptr.hpp>

#include <cmath>
#include <cstring>

namespace postfx::demo::gltf {
namespace {

// The image a texture index shows (-1 stays -1). Textures only add a sampler,
// which the demo does not use (it samples every image linear/repeat).
int textureImage(const Context& ctx, const tinygltf::TextureInfo& info) {
  return info.index < 0 ? -1 : ctx.model.textures[size_t(info.index)].source;
}

// extras.postfx.NAME: a number in [0, 1], or absent (0).
Status readMask(const Context& ctx, size_t materialIndex, const tinygltf::Value& postfx, const char* name,
                float& out) {
  if (!postfx.Has(name)) return okStatus();
  const tinygltf::Value& v = postfx.Get(name);
  const double d = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
  if (!v.IsNumber() || !(d >= 0.0 && d <= 1.0))
    return fail(ctx, named("material", materialIndex),
                std::string("extras.postfx.") + name + " must be a number in [0, 1]");
  out = float(d);
  return okStatus();
}

}  // namespace

Result<ImageRgba8> convertImage(const Context& ctx, size_t imageIndex) {
  const tinygltf::Image& img = ctx.model.images[imageIndex];
  const std::string where = named("image", imageIndex);
  if (img.image.empty()) {
    // tinygltf keeps going (a warning) when an external image file is missing.
    if (!img.uri.empty())
      return fail(ctx, where, "'" + img.uri + "' could not be read", ErrorCode::FileNotFound);
    return fail(ctx, where, "has no pixels (not decodable)");
  }
  // tinygltf expands every image to 4 channels (preserve-channels is off);
  // 16-bit PNGs arrive as 16 bits per channel and are rounded to 8.
  const int bytesPerChannel = img.bits == 16 ? 2 : 1;
  if (img.width <= 0 || img.height <= 0 || img.component != 4 || (img.bits != 8 && img.bits != 16) ||
      img.image.size() != size_t(img.width) * size_t(img.height) * 4 * size_t(bytesPerChannel))
    return fail(ctx, where, "decoded to an unexpected layout (" + std::to_string(img.width) + "x" +
                                std::to_string(img.height) + ", " + std::to_string(img.component) + " channels, " +
                                std::to_string(img.bits) + " bits)");
  ImageRgba8 out;
  out.width = uint32_t(img.width);
  out.height = uint32_t(img.height);
  const size_t values = out.width * size_t(out.height) * 4;
  out.pixels.resize(values);
  if (bytesPerChannel == 1) {
    out.pixels.assign(img.image.begin(), img.image.end());
  } else {
    for (size_t i = 0; i < values; ++i) {
      uint16_t v;
      std::memcpy(&v, &img.image[2 * i], 2);
      out.pixels[i] = uint8_t((v + 128u) / 257u);
    }
  }
  return out;
}

Result<Material> convertMaterial(const Context& ctx, size_t materialIndex) {
  const tinygltf::Material& m = ctx.model.materials[materialIndex];
  const std::string where = named("material", materialIndex);
  Material out;
  out.name = m.name;
  const auto& bc = m.pbrMetallicRoughness.baseColorFactor;
  const auto& ef = m.emissiveFactor;  // empty when absent
  if (bc.size() != 4 || (!ef.empty() && ef.size() != 3))
    return fail(ctx, where, "baseColorFactor/emissiveFactor must have 4/3 numbers");
  for (int i = 0; i < 4; ++i) out.baseColorFactor[i] = float(bc[size_t(i)]);
  for (int i = 0; i < 3 && !ef.empty(); ++i) out.emissiveFactor[i] = float(ef[size_t(i)]);
  for (int i = 0; i < 4; ++i)
    if (!(out.baseColorFactor[i] >= 0.0f && out.baseColorFactor[i] <= 1.0f) ||
        (i < 3 && !(out.emissiveFactor[i] >= 0.0f && out.emissiveFactor[i] <= 1.0f)))
      return fail(ctx, where, "baseColorFactor/emissiveFactor components must lie in [0, 1]");
  for (const auto* info : {&m.pbrMetallicRoughness.baseColorTexture, &m.emissiveTexture})
    if (info->index >= 0 && info->texCoord != 0)
      return fail(ctx, where, "a texture uses TEXCOORD_" + std::to_string(info->texCoord) +
                                  "; this loader reads TEXCOORD_0 only", ErrorCode::Unsupported);
  out.baseColorTexture = textureImage(ctx, m.pbrMetallicRoughness.baseColorTexture);
  out.emissiveTexture = textureImage(ctx, m.emissiveTexture);
  out.doubleSided = m.doubleSided;
  if (auto it = m.extensions.find("KHR_materials_emissive_strength"); it != m.extensions.end()) {
    if (it->second.Has("emissiveStrength")) {
      const tinygltf::Value& v = it->second.Get("emissiveStrength");
      const double s = v.IsNumber() ? v.GetNumberAsDouble() : -1.0;
      if (!(s >= 0.0) || !std::isfinite(float(s)))
        return fail(ctx, where, "KHR_materials_emissive_strength.emissiveStrength must be a finite number >= 0");
      out.emissiveStrength = float(s);
    }
  }
  if (m.extras.IsObject() && m.extras.Has("postfx")) {
    const tinygltf::Value& postfx = m.extras.Get("postfx");
    if (!postfx.IsObject()) return fail(ctx, where, "extras.postfx must be an object");
    POSTFX_TRY(readMask(ctx, materialIndex, postfx, "heat", out.heat));
    POSTFX_TRY(readMask(ctx, materialIndex, postfx, "glass", out.glass));
    POSTFX_TRY(readMask(ctx, materialIndex, postfx, "fire", out.fire));
  }
  return out;
}

Node convertNode(const Context& ctx, size_t nodeIndex) {
  const tinygltf::Node& n = ctx.model.nodes[nodeIndex];
  Node out;
  out.name = n.name;
  out.children = n.children;
  out.mesh = n.mesh;
  out.skin = n.skin;
  out.camera = n.camera;
  if (n.translation.size() == 3)
    out.translation = glm::vec3(float(n.translation[0]), float(n.translation[1]), float(n.translation[2]));
  if (n.rotation.size() == 4)  // glTF x,y,z,w -> glm's w,x,y,z constructor
    out.rotation = glm::normalize(
        glm::quat(float(n.rotation[3]), float(n.rotation[0]), float(n.rotation[1]), float(n.rotation[2])));
  if (n.scale.size() == 3) out.scale = glm::vec3(float(n.scale[0]), float(n.scale[1]), float(n.scale[2]));
  if (n.matrix.size() == 16) {
    out.hasMatrix = true;
    float m[16];
    for (size_t i = 0; i < 16; ++i) m[i] = float(n.matrix[i]);  // column-major in both
    out.matrix = glm::make_mat4(m);
  }
  out.weights.assign(n.weights.begin(), n.weights.end());
  return out;
}

Camera convertCamera(const Context& ctx, size_t cameraIndex) {
  const tinygltf::Camera& c = ctx.model.cameras[cameraIndex];
  Camera out;
  out.name = c.name;
  out.perspective = c.type == "perspective";
  if (out.perspective) {
    out.yfov = float(c.perspective.yfov);
    out.aspectRatio = float(c.perspective.aspectRatio);
    out.znear = float(c.perspective.znear);
    out.zfar = float(c.perspective.zfar);
  } else {
    out.xmag = float(c.orthographic.xmag);
    out.ymag = float(c.orthographic.ymag);
    out.znear = float(c.orthographic.znear);
    out.zfar = float(c.orthographic.zfar);
  }
  return out;
}

Result<Skin> convertSkin(const Context& ctx, size_t skinIndex) {
  const tinygltf::Skin& s = ctx.model.skins[skinIndex];
  Skin out;
  out.name = s.name;
  out.joints = s.joints;
  out.skeleton = s.skeleton;
  out.inverseBind.assign(s.joints.size(), glm::mat4(1.0f));
  if (s.inverseBindMatrices < 0) return out;
  const std::string where = named("skin", skinIndex);
  auto m = readFloats(ctx, s.inverseBindMatrices, {where, "inverseBindMatrices", TINYGLTF_TYPE_MAT4, kF32});
  if (!m.ok()) return m.error();
  if (m->size() / 16 < s.joints.size())
    return fail(ctx, where, "inverseBindMatrices (accessor " + std::to_string(s.inverseBindMatrices) + ") has " +
                                std::to_string(m->size() / 16) + " matrices for " + std::to_string(s.joints.size()) +
                                " joints");
  POSTFX_TRY(requireFinite(ctx, s.inverseBindMatrices, *m, 16, "inverseBindMatrices"));
  for (size_t j = 0; j < s.joints.size(); ++j) out.inverseBind[j] = glm::make_mat4(&(*m)[16 * j]);
  return out;
}

}  // namespace postfx::demo::gltf
