#include "postfx/chain.hpp"

#include <algorithm>
#include <array>
#include <cstring>

#include "postfx/color.hpp"
#include "postfx/generators.hpp"

namespace postfx {

// One pass of an effect instance: its pipelines (one per target format, made
// on first use), its cbuffer bytes, its output target, and its bound inputs.
struct Chain::Pass {
  std::array<PipelineHandle, 4> pipelines{};  // indexed by Format
  std::vector<uint8_t> uniforms;              // sized at insert
  std::vector<PassInput> inputs;              // sized at insert
  TextureHandle output;
  TextureDesc outputDesc{};
};

struct Chain::Instance {
  EffectHandle handle;
  std::shared_ptr<const EffectDefinition> def;
  std::vector<ParamComponents> values;
  std::vector<Pass> passes;
  struct Resource {
    TextureHandle texture;
    const Generator* generator = nullptr;
    std::vector<float> texels;     // generator output, sized at insert
    std::vector<uint8_t> upload;   // bytes in `format`, sized at insert
    Format format = Format::RGBA16F;
    bool dirty = true;
  };
  std::vector<Resource> resources;
};

Chain::Chain(Device& device, Registry& registry, ChainOptions options)
    : device_(device), registry_(registry), options_(options) {}

Chain::~Chain() {
  for (auto& e : effects_) release(*e);
}

void Chain::release(Instance& inst) {
  for (Pass& p : inst.passes) {
    for (PipelineHandle& h : p.pipelines)
      if (h) device_.destroyPipeline(h);
    if (p.output) device_.destroyTexture(p.output);
    p = Pass{};
  }
  for (auto& r : inst.resources)
    if (r.texture) device_.destroyTexture(r.texture);
  inst.resources.clear();
}

Chain::Instance* Chain::find(EffectHandle effect) const {
  for (const auto& e : effects_)
    if (e->handle == effect) return e.get();
  return nullptr;
}

size_t Chain::size() const { return effects_.size(); }

std::vector<ChainEntry> Chain::effects() const {
  std::vector<ChainEntry> out;
  for (const auto& e : effects_)
    out.push_back({e->handle, e->def->desc.name,
                   e->def->desc.path.rfind("<built-in>", 0) == 0 ? "built-in" : e->def->desc.path});
  return out;
}

Result<size_t> Chain::resolvePosition(const Position& where) const {
  switch (where.kind) {
    case Position::Kind::End: return effects_.size();
    case Position::Kind::Index:
      if (where.index > effects_.size())
        return makeError(ErrorCode::InvalidArgument, "position " + std::to_string(where.index) +
                                                         " is past the end of a chain of " +
                                                         std::to_string(effects_.size()));
      return where.index;
    case Position::Kind::Before:
    case Position::Kind::After:
      for (size_t i = 0; i < effects_.size(); ++i)
        if (effects_[i]->handle == where.relativeTo) return i + (where.kind == Position::Kind::After ? 1 : 0);
      return makeError(ErrorCode::InvalidHandle, "the effect to insert next to is not in this chain");
  }
  return effects_.size();
}

Status Chain::prepareResources(Instance& inst) {
  for (auto& r : inst.resources) {
    if (!r.dirty) continue;
    r.generator->generate(inst.def->desc, inst.values, r.texels);
    if (r.format == Format::RGBA32F) {
      std::memcpy(r.upload.data(), r.texels.data(), r.upload.size());
    } else {
      for (size_t i = 0; i < r.texels.size(); ++i) {
        const uint16_t h = floatToHalf(r.texels[i]);
        std::memcpy(r.upload.data() + i * 2, &h, 2);
      }
    }
    POSTFX_TRY(device_.upload(r.texture, r.upload));
    r.dirty = false;
  }
  return okStatus();
}

Result<PipelineHandle> Chain::pipelineFor(Instance& inst, size_t passIndex, Format format) {
  Pass& pass = inst.passes[passIndex];
  PipelineHandle& slot = pass.pipelines[size_t(format)];
  if (slot) return slot;
  const CompiledPass& cp = inst.def->passes[passIndex];
  PipelineDesc desc;
  desc.vertexSpirv = registry_.vertexShader(cp.reflection.readsTexcoord);
  desc.fragmentSpirv = cp.spirv;
  desc.fragmentEntry = cp.desc.entry;
  desc.textureCount = uint32_t(cp.desc.inputs.size());
  desc.uniformBytes = cp.reflection.uniformBytes;
  desc.targetFormat = format;
  desc.debugName = inst.def->desc.name + "." + cp.desc.name;
  auto p = device_.createPipeline(desc);
  if (!p) return p.error();
  slot = *p;
  return slot;
}

Result<EffectHandle> Chain::insert(std::string_view nameOrPath, const ParamOverrides& params, Position where) {
  auto position = resolvePosition(where);
  if (!position) return position.error();
  auto def = registry_.load(nameOrPath);
  if (!def) return def.error();

  auto inst = std::make_unique<Instance>();
  inst->def = *def;
  const EffectDescription& d = inst->def->desc;
  for (const auto& p : d.params) inst->values.push_back(p.defaultValue);
  for (const auto& [name, value] : params) {
    auto it = std::find_if(d.params.begin(), d.params.end(), [&](const ParamDesc& p) { return p.name == name; });
    if (it == d.params.end())
      return makeError(ErrorCode::UnknownParameter, "effect '" + d.name + "' has no parameter '" + name + "'");
    auto c = checkParam(*it, value);
    if (!c) return c.error();
    inst->values[size_t(it - d.params.begin())] = *c;
  }
  // Device objects: on any failure release what was made, leave the chain as it was.
  auto fail = [&](Error e) -> Result<EffectHandle> {
    release(*inst);
    return e;
  };
  for (const auto& r : d.resources) {
    Instance::Resource res;
    res.generator = findGenerator(r.generator);
    res.texels.assign(size_t(r.width) * 4, 0.0f);
    res.format = r.format;
    res.upload.assign(size_t(r.width) * bytesPerPixel(r.format), 0);
    auto tex = device_.createTexture({r.width, 1, r.format});
    if (!tex) return fail(tex.error());
    res.texture = *tex;
    inst->resources.push_back(std::move(res));
  }
  if (auto s = prepareResources(*inst); !s) return fail(s.error());
  inst->passes.resize(inst->def->passes.size());
  for (size_t i = 0; i < inst->passes.size(); ++i) {
    const CompiledPass& cp = inst->def->passes[i];
    inst->passes[i].uniforms.assign(cp.reflection.uniformBytes, 0);
    inst->passes[i].inputs.assign(cp.desc.inputs.size(), PassInput{});
    // Create one pipeline now so that backend compile/link errors surface at insert.
    auto p = pipelineFor(*inst, i, cp.desc.format.value_or(options_.intermediateFormat));
    if (!p) return fail(p.error());
  }
  inst->handle = EffectHandle{nextHandle_++};
  const EffectHandle handle = inst->handle;
  effects_.insert(effects_.begin() + std::ptrdiff_t(*position), std::move(inst));
  return handle;
}

Status Chain::remove(EffectHandle effect) {
  for (auto it = effects_.begin(); it != effects_.end(); ++it) {
    if ((*it)->handle == effect) {
      release(**it);
      effects_.erase(it);
      return okStatus();
    }
  }
  return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
}

Status Chain::setParam(EffectHandle effect, std::string_view name, const ParamValue& value) {
  Instance* inst = find(effect);
  if (!inst) return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i) {
    if (params[i].name != name) continue;
    auto c = checkParam(params[i], value);
    if (!c) return c.error();
    inst->values[i] = *c;
    for (auto& r : inst->resources)
      for (const char* p : r.generator->params)
        if (name == p) r.dirty = true;
    return okStatus();
  }
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

Result<ParamValue> Chain::param(EffectHandle effect, std::string_view name) const {
  const Instance* inst = find(effect);
  if (!inst) return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
  const auto& params = inst->def->desc.params;
  for (size_t i = 0; i < params.size(); ++i)
    if (params[i].name == name) return toValue(params[i], inst->values[i]);
  return makeError(ErrorCode::UnknownParameter,
                   "effect '" + inst->def->desc.name + "' has no parameter '" + std::string(name) + "'");
}

Result<std::vector<ParamDesc>> Chain::params(EffectHandle effect) const {
  const Instance* inst = find(effect);
  if (!inst) return makeError(ErrorCode::InvalidHandle, "effect handle " + std::to_string(effect.id) + " is not in this chain");
  return inst->def->desc.params;
}

namespace {

void writeUniform(std::vector<uint8_t>& block, const UniformSlot& slot, const double* c) {
  if (slot.offset < 0) return;
  uint8_t* dst = block.data() + slot.offset;
  switch (slot.type) {
    case UniformType::Float:
    case UniformType::Float2:
    case UniformType::Float3:
    case UniformType::Float4: {
      const int n = 1 + int(slot.type) - int(UniformType::Float);
      for (int i = 0; i < n; ++i) {
        const float f = float(c[i]);
        std::memcpy(dst + 4 * i, &f, 4);
      }
      break;
    }
    case UniformType::Int:
    case UniformType::Uint:
    case UniformType::Bool: {
      const int32_t v = int32_t(c[0]);
      std::memcpy(dst, &v, 4);
      break;
    }
    case UniformType::Other: break;
  }
}

}  // namespace

Result<TextureHandle> Chain::apply(const FrameInputs& frame) {
  auto inputDesc = device_.describe(frame.color);
  if (!inputDesc) return inputDesc.error();
  const TextureDesc in = *inputDesc;
  TextureHandle current = frame.color;
  for (size_t e = 0; e < effects_.size(); ++e) {
    Instance& inst = *effects_[e];
    POSTFX_TRY(prepareResources(inst));
    for (size_t p = 0; p < inst.passes.size(); ++p) {
      Pass& pass = inst.passes[p];
      const CompiledPass& cp = inst.def->passes[p];
      const bool chainOutput = e + 1 == effects_.size() && p + 1 == inst.passes.size();
      const Format format = chainOutput ? options_.outputFormat.value_or(in.format)
                                        : cp.desc.format.value_or(options_.intermediateFormat);
      const TextureDesc want{in.width, in.height, format};
      if (!pass.output || pass.outputDesc.width != want.width || pass.outputDesc.height != want.height ||
          pass.outputDesc.format != want.format) {
        if (pass.output) device_.destroyTexture(pass.output);
        pass.output = {};
        auto t = device_.createTexture(want);
        if (!t) return t.error();
        pass.output = *t;
        pass.outputDesc = want;
      }
      auto pipeline = pipelineFor(inst, p, format);
      if (!pipeline) return pipeline.error();
      for (size_t i = 0; i < pass.inputs.size(); ++i) {
        const int32_t src = cp.inputSources[i];
        pass.inputs[i].filter = cp.desc.inputs[i].filter;
        pass.inputs[i].texture = src == -1 ? current
                                 : src >= 0 ? inst.passes[size_t(src)].output
                                            : inst.resources[size_t(-2 - src)].texture;
      }
      const double reserved[][2] = {{double(want.width), double(want.height)},
                                    {1.0 / want.width, 1.0 / want.height},
                                    {double(in.width), double(in.height)},
                                    {frame.time, 0},
                                    {frame.dt, 0}};
      for (size_t r = 0; r < cp.reservedSlots.size(); ++r) writeUniform(pass.uniforms, cp.reservedSlots[r], reserved[r]);
      for (size_t k = 0; k < cp.paramSlots.size(); ++k) writeUniform(pass.uniforms, cp.paramSlots[k], inst.values[k].data());
      PassDesc draw;
      draw.pipeline = *pipeline;
      draw.inputs = pass.inputs;
      draw.uniforms = pass.uniforms;
      draw.target = pass.output;
      POSTFX_TRY(device_.draw(draw));
    }
    current = inst.passes.back().output;
  }
  POSTFX_TRY(device_.submit());
  return current;
}

}  // namespace postfx
