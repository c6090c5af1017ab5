// Mesh primitives: attributes, indices (triangulated), skinning data and morph
// targets, decoded and checked.
//
// Modes: TRIANGLES as is; TRIANGLE_STRIP and TRIANGLE_FAN are triangulated
// (glTF spec 3.7.2.1 vertex order, so winding is kept); POINTS and LINE* are
// Unsupported. Skin weights: each vertex's must be finite, >= 0 and sum to
// more than kMinWeightSum (1e-3: below that normalising amplifies noise; the
// smallest non-zero normalized-u8 sum is 1/255), then are scaled to sum 1.
#include "scene/gltf_internal.hpp"

#include <cmath>

namespace postfx::demo::gltf {
namespace {

constexpr float kMinWeightSum = 1e-3f;

std::vector<glm::vec3> toVec3(const std::vector<float>& f) {
  std::vector<glm::vec3> out(f.size() / 3);
  for (size_t i = 0; i < out.size(); ++i) out[i] = {f[3 * i], f[3 * i + 1], f[3 * i + 2]};
  return out;
}

int attribute(const std::map<std::string, int>& attributes, const char* name) {
  auto it = attributes.find(name);
  return it == attributes.end() ? -1 : it->second;
}

// Reads a VEC3 attribute that must have `vertexCount` finite elements.
Result<std::vector<glm::vec3>> readVec3(const Context& ctx, const std::string& where, int accessor,
                                        const char* semantic, uint32_t encodings, size_t vertexCount) {
  auto values = readFloats(ctx, accessor, {where, semantic, TINYGLTF_TYPE_VEC3, encodings});
  if (!values.ok()) return values.error();
  if (values->size() / 3 != vertexCount)
    return fail(ctx, where, std::string(semantic) + " (accessor " + std::to_string(accessor) + ") has " +
                                std::to_string(values->size() / 3) + " elements, POSITION has " +
                                std::to_string(vertexCount));
  POSTFX_TRY(requireFinite(ctx, accessor, *values, 3, semantic));
  return toVec3(*values);
}

// The index list as triangles (mode 4, 5 or 6), every index < vertexCount.
Status readTriangles(const Context& ctx, const std::string& where, const tinygltf::Primitive& p,
                     size_t vertexCount, std::vector<uint32_t>& out) {
  std::vector<uint32_t> raw;
  if (p.indices >= 0) {
    auto read = readUints(ctx, p.indices, {where, "indices", TINYGLTF_TYPE_SCALAR, kU8 | kU16 | kU32});
    if (!read.ok()) return read.error();
    raw = std::move(*read);
    for (size_t i = 0; i < raw.size(); ++i)
      if (raw[i] >= vertexCount)
        return fail(ctx, where, "index " + std::to_string(i) + " (accessor " + std::to_string(p.indices) +
                                    ") is " + std::to_string(raw[i]) + ", not below the vertex count " +
                                    std::to_string(vertexCount));
  } else {
    raw.resize(vertexCount);
    for (size_t i = 0; i < vertexCount; ++i) raw[i] = uint32_t(i);
  }
  const int mode = p.mode < 0 ? TINYGLTF_MODE_TRIANGLES : p.mode;
  if (mode == TINYGLTF_MODE_TRIANGLES) {
    if (raw.size() % 3 != 0)
      return fail(ctx, where, std::to_string(raw.size()) + " indices are not a whole number of triangles");
    out = std::move(raw);
    return okStatus();
  }
  if (mode != TINYGLTF_MODE_TRIANGLE_STRIP && mode != TINYGLTF_MODE_TRIANGLE_FAN)
    return fail(ctx, where, "mode " + std::to_string(mode) +
                                " (points or lines) is not supported; only triangles, strips and fans",
                ErrorCode::Unsupported);
  if (raw.size() < 3) return fail(ctx, where, "a strip or fan needs at least 3 indices");
  out.clear();
  out.reserve((raw.size() - 2) * 3);
  for (size_t i = 0; i + 2 < raw.size(); ++i) {
    if (mode == TINYGLTF_MODE_TRIANGLE_STRIP)
      out.insert(out.end(), {raw[i], raw[i + 1 + i % 2], raw[i + 2 - i % 2]});
    else
      out.insert(out.end(), {raw[i + 1], raw[i + 2], raw[0]});
  }
  return okStatus();
}

// Area-weighted vertex normals (cross products summed per vertex).
std::vector<glm::vec3> computeNormals(const std::vector<glm::vec3>& pos, const std::vector<uint32_t>& idx) {
  std::vector<glm::vec3> n(pos.size(), glm::vec3(0.0f));
  for (size_t t = 0; t + 2 < idx.size(); t += 3) {
    const glm::vec3 c = glm::cross(pos[idx[t + 1]] - pos[idx[t]], pos[idx[t + 2]] - pos[idx[t]]);
    for (int k = 0; k < 3; ++k) n[idx[t + size_t(k)]] += c;
  }
  for (auto& v : n) {
    const float len = glm::length(v);
    v = len > 0.0f ? v / len : glm::vec3(0.0f, 0.0f, 1.0f);
  }
  return n;
}

Status readSkinning(const Context& ctx, const std::string& where, const tinygltf::Primitive& p, Primitive& out) {
  const int j = attribute(p.attributes, "JOINTS_0"), w = attribute(p.attributes, "WEIGHTS_0");
  if (j < 0 && w < 0) return okStatus();
  if (j < 0 || w < 0) return fail(ctx, where, "has only one of JOINTS_0 and WEIGHTS_0");
  auto joints = readUints(ctx, j, {where, "JOINTS_0", TINYGLTF_TYPE_VEC4, kU8 | kU16});
  if (!joints.ok()) return joints.error();
  auto weights = readFloats(ctx, w, {where, "WEIGHTS_0", TINYGLTF_TYPE_VEC4, kF32 | kU8N | kU16N});
  if (!weights.ok()) return weights.error();
  const size_t n = out.positions.size();
  if (joints->size() != n * 4 || weights->size() != n * 4)
    return fail(ctx, where, "JOINTS_0/WEIGHTS_0 counts differ from the vertex count " + std::to_string(n));
  out.joints.resize(n);
  out.weights.resize(n);
  for (size_t v = 0; v < n; ++v) {
    const float* wv = &(*weights)[4 * v];
    float sum = 0.0f;
    for (int k = 0; k < 4; ++k) {
      if (!std::isfinite(wv[k]) || wv[k] < 0.0f)
        return fail(ctx, where, "vertex " + std::to_string(v) + " weight " + std::to_string(k) +
                                    " (accessor " + std::to_string(w) + ") is negative, NaN or infinite");
      sum += wv[k];
    }
    if (!(sum > kMinWeightSum))
      return fail(ctx, where, "vertex " + std::to_string(v) + " skin weights (accessor " + std::to_string(w) +
                                  ") sum to " + std::to_string(sum) + ", ~0 (need > 1e-3)");
    out.weights[v] = glm::vec4(wv[0], wv[1], wv[2], wv[3]) / sum;
    const uint32_t* jv = &(*joints)[4 * v];
    out.joints[v] = glm::u16vec4(jv[0], jv[1], jv[2], jv[3]);
  }
  return okStatus();
}

Result<Primitive> convertPrimitive(const Context& ctx, const std::string& where, const tinygltf::Primitive& p) {
  Primitive out;
  out.material = p.material;
  const int pos = attribute(p.attributes, "POSITION");
  if (pos < 0) return fail(ctx, where, "has no POSITION attribute");
  auto positions = readFloats(ctx, pos, {where, "POSITION", TINYGLTF_TYPE_VEC3, positionEncodings(ctx, false)});
  if (!positions.ok()) return positions.error();
  POSTFX_TRY(requireFinite(ctx, pos, *positions, 3, "POSITION"));
  out.positions = toVec3(*positions);
  const size_t n = out.positions.size();

  POSTFX_TRY(readTriangles(ctx, where, p, n, out.indices));

  if (const int nor = attribute(p.attributes, "NORMAL"); nor >= 0) {
    auto normals = readVec3(ctx, where, nor, "NORMAL", normalEncodings(ctx), n);
    if (!normals.ok()) return normals.error();
    out.normals = std::move(*normals);
  } else {
    out.normals = computeNormals(out.positions, out.indices);
  }

  if (const int uv = attribute(p.attributes, "TEXCOORD_0"); uv >= 0) {
    auto uvs = readFloats(ctx, uv, {where, "TEXCOORD_0", TINYGLTF_TYPE_VEC2, texcoordEncodings(ctx)});
    if (!uvs.ok()) return uvs.error();
    if (uvs->size() / 2 != n)
      return fail(ctx, where, "TEXCOORD_0 has " + std::to_string(uvs->size() / 2) + " elements, POSITION has " +
                                  std::to_string(n));
    POSTFX_TRY(requireFinite(ctx, uv, *uvs, 2, "TEXCOORD_0"));
    out.uv0.resize(n);
    for (size_t i = 0; i < n; ++i) out.uv0[i] = {(*uvs)[2 * i], (*uvs)[2 * i + 1]};
  } else {
    out.uv0.assign(n, glm::vec2(0.0f));
  }

  POSTFX_TRY(readSkinning(ctx, where, p, out));

  for (size_t t = 0; t < p.targets.size(); ++t) {
    const std::string twhere = where + " target " + std::to_string(t);
    MorphTarget target;
    if (const int a = attribute(p.targets[t], "POSITION"); a >= 0) {
      auto v = readVec3(ctx, twhere, a, "POSITION", positionEncodings(ctx, true), n);
      if (!v.ok()) return v.error();
      target.positions = std::move(*v);
    } else {
      target.positions.assign(n, glm::vec3(0.0f));
    }
    if (const int a = attribute(p.targets[t], "NORMAL"); a >= 0) {
      auto v = readVec3(ctx, twhere, a, "NORMAL", normalEncodings(ctx), n);
      if (!v.ok()) return v.error();
      target.normals = std::move(*v);
    } else {
      target.normals.assign(n, glm::vec3(0.0f));
    }
    out.targets.push_back(std::move(target));
  }
  return out;
}

}  // namespace

Result<Mesh> convertMesh(const Context& ctx, size_t meshIndex) {
  const tinygltf::Mesh& m = ctx.model.meshes[meshIndex];
  Mesh out;
  out.name = m.name;
  if (m.primitives.empty()) return fail(ctx, named("mesh", meshIndex), "has no primitives");
  for (size_t p = 0; p < m.primitives.size(); ++p) {
    const std::string where = named("mesh", meshIndex) + " primitive " + std::to_string(p);
    auto prim = convertPrimitive(ctx, where, m.primitives[p]);
    if (!prim.ok()) return prim.error();
    if (p > 0 && prim->targets.size() != out.primitives[0].targets.size())
      return fail(ctx, where, "has " + std::to_string(prim->targets.size()) + " morph targets, primitive 0 has " +
                                  std::to_string(out.primitives[0].targets.size()));
    out.primitives.push_back(std::move(*prim));
  }
  const size_t targets = out.primitives[0].targets.size();
  if (!m.weights.empty() && m.weights.size() != targets)
    return fail(ctx, named("mesh", meshIndex), "has " + std::to_string(m.weights.size()) +
                                                   " default weights for " + std::to_string(targets) +
                                                   " morph targets");
  out.weights.assign(targets, 0.0f);
  for (size_t i = 0; i < m.weights.size(); ++i) {
    if (!std::isfinite(float(m.weights[i])))
      return fail(ctx, named("mesh", meshIndex), "weight " + std::to_string(i) + " is NaN or infinite");
    out.weights[i] = float(m.weights[i]);
  }
  return out;
}

Status checkSkinnedJoints(const Context& ctx, const Scene& scene) {
  for (size_t n = 0; n < scene.nodes.size(); ++n) {
    const Node& node = scene.nodes[n];
    if (node.mesh < 0 || node.skin < 0) continue;
    const size_t jointCount = scene.skins[size_t(node.skin)].joints.size();
    const Mesh& mesh = scene.meshes[size_t(node.mesh)];
    for (size_t p = 0; p < mesh.primitives.size(); ++p) {
      const auto& joints = mesh.primitives[p].joints;
      for (size_t v = 0; v < joints.size(); ++v)
        for (int k = 0; k < 4; ++k)
          if (joints[v][k] >= jointCount)
            return fail(ctx, named("mesh", size_t(node.mesh)) + " primitive " + std::to_string(p),
                        "vertex " + std::to_string(v) + " uses joint " + std::to_string(joints[v][k]) +
                            " but skin " + std::to_string(node.skin) + " (on node " + std::to_string(n) +
                            ") has " + std::to_string(jointCount) + " joints");
    }
  }
  return okStatus();
}

}  // namespace postfx::demo::gltf
