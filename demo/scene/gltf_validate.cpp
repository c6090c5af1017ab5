// Document checks that need no accessor data: required extensions, every
// index one object makes to another, node transforms, cameras, and the byte
// layout of every accessor (used or not).
#include "scene/gltf_internal.hpp"

#include <algorithm>
#include <cmath>

namespace postfx::demo::gltf {
namespace {

// Finite once converted to the float the Scene stores (1e300 is not).
bool finite(double x) { return std::isfinite(float(x)); }

bool finiteAll(const std::vector<double>& v) { return std::all_of(v.begin(), v.end(), finite); }

// "FILE: WHERE: FIELD refers to missing KIND I" unless 0 <= index < count
// (or index == -1 when optional).
Status ref(const Context& ctx, const std::string& where, const char* field, int index, size_t count,
           const char* kind, bool optional = true) {
  if ((optional && index == -1) || (index >= 0 && size_t(index) < count)) return okStatus();
  return fail(ctx, where, std::string(field) + " refers to missing " + kind + " " + std::to_string(index) +
                              " (the file has " + std::to_string(count) + ")");
}

Status checkExtensions(const Context& ctx) {
  const auto& supported = supportedExtensions();
  const auto& required = ctx.model.extensionsRequired;
  for (size_t i = 0; i < required.size(); ++i) {
    if (std::find(supported.begin(), supported.end(), required[i]) != supported.end()) continue;
    std::string list;
    for (const auto& s : supported) list += (list.empty() ? "" : ", ") + s;
    return fail(ctx, "extensionsRequired " + std::to_string(i),
                "'" + required[i] + "' is not supported by this loader (supported: " + list + ")",
                ErrorCode::Unsupported);
  }
  return okStatus();
}

Status checkMeshRefs(const Context& ctx) {
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.meshes.size(); ++i) {
    for (size_t p = 0; p < m.meshes[i].primitives.size(); ++p) {
      const auto& prim = m.meshes[i].primitives[p];
      const std::string where = named("mesh", i) + " primitive " + std::to_string(p);
      POSTFX_TRY(ref(ctx, where, "material", prim.material, m.materials.size(), "material"));
      POSTFX_TRY(ref(ctx, where, "indices", prim.indices, m.accessors.size(), "accessor"));
      for (const auto& [name, accessor] : prim.attributes)
        POSTFX_TRY(ref(ctx, where, name.c_str(), accessor, m.accessors.size(), "accessor", false));
      for (size_t t = 0; t < prim.targets.size(); ++t)
        for (const auto& [name, accessor] : prim.targets[t])
          POSTFX_TRY(ref(ctx, where + " target " + std::to_string(t), name.c_str(), accessor, m.accessors.size(),
                         "accessor", false));
    }
  }
  return okStatus();
}

Status checkMaterialRefs(const Context& ctx) {
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.materials.size(); ++i) {
    const auto& mat = m.materials[i];
    const std::string where = named("material", i);
    POSTFX_TRY(ref(ctx, where, "baseColorTexture", mat.pbrMetallicRoughness.baseColorTexture.index,
                   m.textures.size(), "texture"));
    POSTFX_TRY(ref(ctx, where, "emissiveTexture", mat.emissiveTexture.index, m.textures.size(), "texture"));
    POSTFX_TRY(ref(ctx, where, "normalTexture", mat.normalTexture.index, m.textures.size(), "texture"));
    POSTFX_TRY(ref(ctx, where, "occlusionTexture", mat.occlusionTexture.index, m.textures.size(), "texture"));
    POSTFX_TRY(ref(ctx, where, "metallicRoughnessTexture",
                   mat.pbrMetallicRoughness.metallicRoughnessTexture.index, m.textures.size(), "texture"));
  }
  for (size_t i = 0; i < m.textures.size(); ++i) {
    POSTFX_TRY(ref(ctx, named("texture", i), "source", m.textures[i].source, m.images.size(), "image", false));
    POSTFX_TRY(ref(ctx, named("texture", i), "sampler", m.textures[i].sampler, m.samplers.size(), "sampler"));
  }
  return okStatus();
}

Status checkNodeRefs(const Context& ctx) {
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.nodes.size(); ++i) {
    const auto& n = m.nodes[i];
    const std::string where = named("node", i);
    POSTFX_TRY(ref(ctx, where, "mesh", n.mesh, m.meshes.size(), "mesh"));
    POSTFX_TRY(ref(ctx, where, "skin", n.skin, m.skins.size(), "skin"));
    POSTFX_TRY(ref(ctx, where, "camera", n.camera, m.cameras.size(), "camera"));
    if (n.skin >= 0 && n.mesh < 0) return fail(ctx, where, "has a skin but no mesh");
    const bool trs = !n.translation.empty() || !n.rotation.empty() || !n.scale.empty();
    if (!n.matrix.empty() && n.matrix.size() != 16)
      return fail(ctx, where, "matrix has " + std::to_string(n.matrix.size()) + " numbers, not 16");
    if ((!n.translation.empty() && n.translation.size() != 3) || (!n.rotation.empty() && n.rotation.size() != 4) ||
        (!n.scale.empty() && n.scale.size() != 3))
      return fail(ctx, where, "translation/rotation/scale must have 3/4/3 numbers");
    if (!n.matrix.empty() && trs) return fail(ctx, where, "has both a matrix and translation/rotation/scale");
    if (!finiteAll(n.matrix)) return fail(ctx, where, "matrix has a NaN or infinite element");
    if (!finiteAll(n.translation) || !finiteAll(n.rotation) || !finiteAll(n.scale))
      return fail(ctx, where, "translation, rotation or scale has a NaN or infinite element");
    if (!finiteAll(n.weights)) return fail(ctx, where, "weights has a NaN or infinite element");
    if (n.rotation.size() == 4) {
      const double len = std::sqrt(n.rotation[0] * n.rotation[0] + n.rotation[1] * n.rotation[1] +
                                   n.rotation[2] * n.rotation[2] + n.rotation[3] * n.rotation[3]);
      if (len < 1e-6) return fail(ctx, where, "rotation is a zero quaternion");
    }
    if (!n.weights.empty() && n.mesh >= 0) {
      size_t targets = 0;
      for (const auto& p : m.meshes[size_t(n.mesh)].primitives) targets = std::max(targets, p.targets.size());
      if (n.weights.size() != targets)
        return fail(ctx, where, "has " + std::to_string(n.weights.size()) + " morph weights, its mesh " +
                                    std::to_string(n.mesh) + " has " + std::to_string(targets) + " targets");
    }
  }
  return okStatus();
}

Status checkSkinRefs(const Context& ctx) {
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.skins.size(); ++i) {
    const auto& s = m.skins[i];
    const std::string where = named("skin", i);
    if (s.joints.empty()) return fail(ctx, where, "has no joints");
    for (size_t j = 0; j < s.joints.size(); ++j)
      POSTFX_TRY(ref(ctx, where, ("joint " + std::to_string(j)).c_str(), s.joints[j], m.nodes.size(), "node",
                     false));
    POSTFX_TRY(ref(ctx, where, "skeleton", s.skeleton, m.nodes.size(), "node"));
    POSTFX_TRY(ref(ctx, where, "inverseBindMatrices", s.inverseBindMatrices, m.accessors.size(), "accessor"));
  }
  return okStatus();
}

Status checkAnimationRefs(const Context& ctx) {
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.animations.size(); ++i) {
    const auto& a = m.animations[i];
    for (size_t s = 0; s < a.samplers.size(); ++s) {
      const std::string where = named("animation", i) + " sampler " + std::to_string(s);
      POSTFX_TRY(ref(ctx, where, "input", a.samplers[s].input, m.accessors.size(), "accessor", false));
      POSTFX_TRY(ref(ctx, where, "output", a.samplers[s].output, m.accessors.size(), "accessor", false));
    }
    for (size_t c = 0; c < a.channels.size(); ++c) {
      const std::string where = named("animation", i) + " channel " + std::to_string(c);
      POSTFX_TRY(ref(ctx, where, "sampler", a.channels[c].sampler, a.samplers.size(), "sampler", false));
      POSTFX_TRY(ref(ctx, where, "target node", a.channels[c].target_node, m.nodes.size(), "node"));
    }
  }
  return okStatus();
}

Status checkCameras(const Context& ctx) {
  for (size_t i = 0; i < ctx.model.cameras.size(); ++i) {
    const auto& c = ctx.model.cameras[i];
    const std::string where = named("camera", i);
    if (c.type == "perspective") {
      const auto& p = c.perspective;
      if (!(p.yfov > 0.0 && p.yfov < M_PI) || !(p.znear > 0.0) || !finite(p.znear) ||
          !(p.aspectRatio >= 0.0) || !finite(p.aspectRatio) || !finite(p.zfar) ||
          (p.zfar != 0.0 && !(p.zfar > p.znear)))
        return fail(ctx, where, "perspective needs 0 < yfov < pi, znear > 0, zfar > znear (or absent), "
                                "aspectRatio > 0 (or absent)");
    } else if (c.type == "orthographic") {
      const auto& o = c.orthographic;
      if (o.xmag == 0.0 || o.ymag == 0.0 || !finite(o.xmag) || !finite(o.ymag) || !(o.znear >= 0.0) ||
          !finite(o.zfar) || !(float(o.zfar) > float(o.znear)))
        return fail(ctx, where, "orthographic needs non-zero xmag/ymag, znear >= 0 and zfar > znear");
    } else {
      return fail(ctx, where, "type '" + c.type + "' is neither perspective nor orthographic");
    }
  }
  return okStatus();
}

}  // namespace

const std::vector<std::string>& supportedExtensions() {
  static const std::vector<std::string> list = {"KHR_materials_emissive_strength", "KHR_mesh_quantization"};
  return list;
}

Status validateDocument(const Context& ctx) {
  POSTFX_TRY(checkExtensions(ctx));
  const auto& m = ctx.model;
  for (size_t i = 0; i < m.bufferViews.size(); ++i) {
    const auto& v = m.bufferViews[i];
    POSTFX_TRY(ref(ctx, named("bufferView", i), "buffer", v.buffer, m.buffers.size(), "buffer", false));
    const size_t size = m.buffers[size_t(v.buffer)].data.size();
    if (v.byteLength == 0 || uint64_t(v.byteOffset) + v.byteLength > size)
      return fail(ctx, named("bufferView", i),
                  "bytes [" + std::to_string(v.byteOffset) + ", " + std::to_string(v.byteOffset + v.byteLength) +
                      ") are empty or outside buffer " + std::to_string(v.buffer) + " of " +
                      std::to_string(size) + " bytes");
    if (v.byteStride != 0 && (v.byteStride < 4 || v.byteStride > 252))
      return fail(ctx, named("bufferView", i), "byteStride " + std::to_string(v.byteStride) + " is not in [4, 252]");
  }
  for (size_t i = 0; i < m.accessors.size(); ++i) POSTFX_TRY(checkAccessorLayout(ctx, i));
  POSTFX_TRY(checkMeshRefs(ctx));
  POSTFX_TRY(checkMaterialRefs(ctx));
  POSTFX_TRY(checkNodeRefs(ctx));
  POSTFX_TRY(checkSkinRefs(ctx));
  POSTFX_TRY(checkAnimationRefs(ctx));
  POSTFX_TRY(checkCameras(ctx));
  return okStatus();
}

}  // namespace postfx::demo::gltf
