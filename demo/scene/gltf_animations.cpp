// Animations: samplers (key times strictly increasing, finite, >= 0; outputs
// sized for their interpolation and the channel's path) and channels.
// A sampler's value width comes from the channel(s) using it (3 for T/S, 4
// for R, the mesh's morph-target count for weights); a sampler no channel
// uses keeps its accessor's width. Channels without a target node (allowed
// by the spec for extensions) are dropped.
#include "scene/gltf_internal.hpp"

#include <algorithm>

namespace postfx::demo::gltf {
namespace {

struct PathInfo {
  AnimPath path;
  int type;
  uint32_t encodings;
};

Result<PathInfo> pathInfo(const Context& ctx, const std::string& where, const std::string& path) {
  const uint32_t normalized = kF32 | kS8N | kU8N | kS16N | kU16N;
  const uint32_t vec3 = ctx.quantized ? (normalized | kS8 | kU8 | kS16 | kU16) : kF32;
  if (path == "translation") return PathInfo{AnimPath::Translation, TINYGLTF_TYPE_VEC3, vec3};
  if (path == "rotation") return PathInfo{AnimPath::Rotation, TINYGLTF_TYPE_VEC4, normalized};
  if (path == "scale") return PathInfo{AnimPath::Scale, TINYGLTF_TYPE_VEC3, vec3};
  if (path == "weights") return PathInfo{AnimPath::Weights, TINYGLTF_TYPE_SCALAR, normalized};
  return fail(ctx, where, "target path '" + path + "' is not translation, rotation, scale or weights",
              ErrorCode::Unsupported);
}

Result<Interpolation> interpolationOf(const Context& ctx, const std::string& where, const std::string& name) {
  if (name.empty() || name == "LINEAR") return Interpolation::Linear;
  if (name == "STEP") return Interpolation::Step;
  if (name == "CUBICSPLINE") return Interpolation::CubicSpline;
  return fail(ctx, where, "interpolation '" + name + "' is not LINEAR, STEP or CUBICSPLINE");
}

Status readInput(const Context& ctx, const std::string& where, int accessor, std::vector<float>& out) {
  auto in = readFloats(ctx, accessor, {where, "input", TINYGLTF_TYPE_SCALAR, kF32});
  if (!in.ok()) return in.error();
  POSTFX_TRY(requireFinite(ctx, accessor, *in, 1, "animation input"));
  for (size_t k = 0; k < in->size(); ++k) {
    if ((*in)[k] < 0.0f)
      return fail(ctx, where, "key time " + std::to_string(k) + " (accessor " + std::to_string(accessor) +
                                  ") is negative");
    if (k > 0 && !((*in)[k] > (*in)[k - 1]))
      return fail(ctx, where, "key times (accessor " + std::to_string(accessor) + ") are not strictly increasing at key " +
                                  std::to_string(k) + " (" + std::to_string((*in)[k - 1]) + " then " +
                                  std::to_string((*in)[k]) + ")");
  }
  out = std::move(*in);
  return okStatus();
}

}  // namespace

Result<Animation> convertAnimation(const Context& ctx, size_t animationIndex, const Scene& scene) {
  const tinygltf::Animation& a = ctx.model.animations[animationIndex];
  const std::string base = named("animation", animationIndex);
  Animation out;
  out.name = a.name;
  // Each sampler's use, from its channels (-1 width: not used yet).
  std::vector<int> width(a.samplers.size(), -1);
  std::vector<PathInfo> use(a.samplers.size());
  for (size_t c = 0; c < a.channels.size(); ++c) {
    const auto& ch = a.channels[c];
    const std::string where = base + " channel " + std::to_string(c);
    if (ch.target_node < 0) continue;
    auto info = pathInfo(ctx, where, ch.target_path);
    if (!info.ok()) return info.error();
    const Node& node = scene.nodes[size_t(ch.target_node)];
    int w = info->type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    if (info->path == AnimPath::Weights) {
      w = node.mesh < 0 ? 0 : int(scene.meshes[size_t(node.mesh)].weights.size());
      if (w == 0)
        return fail(ctx, where, "animates the weights of node " + std::to_string(ch.target_node) +
                                    ", which has no mesh with morph targets");
    } else if (node.hasMatrix) {
      return fail(ctx, where, "animates node " + std::to_string(ch.target_node) +
                                  ", which has a matrix (glTF allows only TRS on animated nodes)");
    }
    const auto s = size_t(ch.sampler);
    if (width[s] != -1 && (width[s] != w || use[s].path != info->path))
      return fail(ctx, where, "uses sampler " + std::to_string(s) + " with another path or width than before");
    width[s] = w;
    use[s] = *info;
    out.channels.push_back({ch.target_node, info->path, ch.sampler});
  }
  for (size_t s = 0; s < a.samplers.size(); ++s) {
    const auto& smp = a.samplers[s];
    const std::string where = base + " sampler " + std::to_string(s);
    AnimationSampler as;
    auto interp = interpolationOf(ctx, where, smp.interpolation);
    if (!interp.ok()) return interp.error();
    as.interpolation = *interp;
    POSTFX_TRY(readInput(ctx, where, smp.input, as.input));
    AccessorUse outUse{where, "output", use[s].type, use[s].encodings};
    if (width[s] == -1) {  // unused: its accessor's own width
      const int type = ctx.model.accessors[size_t(smp.output)].type;
      outUse = {where, "output", type, kF32 | kS8N | kU8N | kS16N | kU16N};
      width[s] = type == TINYGLTF_TYPE_SCALAR ? 1 : type == TINYGLTF_TYPE_VEC2 ? 2 : type == TINYGLTF_TYPE_VEC3 ? 3 : 4;
    }
    auto values = readFloats(ctx, smp.output, outUse);
    if (!values.ok()) return values.error();
    POSTFX_TRY(requireFinite(ctx, smp.output, *values, 1, "animation output"));
    as.components = uint32_t(width[s]);
    const size_t perKey = as.components * (as.interpolation == Interpolation::CubicSpline ? 3u : 1u);
    if (values->size() != as.input.size() * perKey)
      return fail(ctx, where, "output (accessor " + std::to_string(smp.output) + ") has " +
                                  std::to_string(values->size()) + " values, " + std::to_string(as.input.size()) +
                                  " keys need " + std::to_string(as.input.size() * perKey));
    as.output = std::move(*values);
    out.duration = std::max(out.duration, as.input.back());
    out.samplers.push_back(std::move(as));
  }
  return out;
}

}  // namespace postfx::demo::gltf
