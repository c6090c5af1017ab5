// The executor's per-effect objects: generated resources and pass pipelines.
#include <algorithm>
#include <cstring>

#include "postfx/color.hpp"
#include "run/executor.hpp"

namespace postfx {

Executor::~Executor() {
  for (auto& f : fused_)
    for (PipelineHandle& h : f.pipelines)
      if (h) device_.destroyPipeline(h);
  for (auto& v : variants_)
    for (PipelineHandle& h : v.pipelines)
      if (h) device_.destroyPipeline(h);
  if (output_) device_.destroyTexture(output_);
  if (countChangedPipeline_) device_.destroyPipeline(countChangedPipeline_);
  if (sumBlocksPipeline_) device_.destroyPipeline(sumBlocksPipeline_);
}

void Executor::release(EffectObjects& objects) {
  for (auto& perFormat : objects.pipelines)
    for (PipelineHandle& h : perFormat)
      if (h) device_.destroyPipeline(h);
  objects.pipelines.clear();
  for (auto& r : objects.resources)
    if (r.texture) device_.destroyTexture(r.texture);
  objects.resources.clear();
  for (auto& h : objects.history)
    for (TextureHandle& t : h.texture)
      if (t) device_.destroyTexture(t), t = {};
  objects.history.clear();
}

Status Executor::prepareResources(EffectInstance& inst) {
  const EffectDescription& d = inst.def->desc;
  for (size_t i = 0; i < inst.objects.resources.size(); ++i) {
    EffectObjects::Resource& r = inst.objects.resources[i];
    if (!r.dirty) continue;
    if (!r.generator->load) r.generator->generate(d, d.resources[i], inst.values, r.texels);
    if (r.format == Format::RGBA32F) {
      std::memcpy(r.upload.data(), r.texels.data(), r.texels.size() * sizeof(float));
    } else {
      for (size_t k = 0; k < r.texels.size(); ++k) {
        const uint16_t h = floatToHalf(r.texels[k]);
        std::memcpy(r.upload.data() + k * 2, &h, 2);
      }
    }
    POSTFX_TRY(device_.upload(r.texture, r.upload));
    r.dirty = false;
  }
  return okStatus();
}

Status Executor::loadFileResource(EffectInstance& inst, size_t i, const std::string& path) {
  EffectObjects::Resource& r = inst.objects.resources[i];
  auto table = r.generator->load(path);
  if (!table) return table.error();
  if (!r.texture || table->width != r.width || table->height != r.height) {
    auto tex = device_.createTexture({table->width, table->height, r.format});
    if (!tex) return tex.error();
    if (r.texture) device_.destroyTexture(r.texture);
    r.texture = *tex;
    r.width = table->width, r.height = table->height;
    r.upload.assign(size_t(r.width) * r.height * bytesPerPixel(r.format), 0);
  }
  r.texels = std::move(table->rgba);
  r.dirty = true;
  return okStatus();
}

Result<PipelineHandle> Executor::createPassPipeline(const EffectInstance& inst, const CompiledPass& cp, Format format) {
  PipelineDesc desc;
  desc.vertexSpirv = RegistryAccess::vertexShader(registry_, cp.reflection.readsTexcoord);
  desc.fragmentSpirv = cp.spirv;
  desc.fragmentEntry = cp.desc.entry;
  desc.textureCount = uint32_t(cp.desc.inputs.size());
  desc.uniformBytes = cp.reflection.uniformBytes;
  desc.targetFormat = format;
  desc.debugName = inst.def->desc.name + "." + cp.desc.name;
  auto p = device_.createPipeline(desc);
  if (p) madePipelines_.push_back(*p);
  return p;
}

Result<PipelineHandle> Executor::pipelineFor(EffectInstance& inst, size_t passIndex, Format format) {
  PipelineHandle& slot = inst.objects.pipelines[passIndex][size_t(format)];
  if (slot) return slot;
  auto p = createPassPipeline(inst, inst.def->passes[passIndex], format);
  if (!p) return p.error();
  slot = *p;
  return slot;
}

Result<PipelineHandle> Executor::variantPipeline(const EffectInstance& inst,
                                                 const std::shared_ptr<const CompiledPass>& variant, Format format) {
  auto it = std::find_if(variants_.begin(), variants_.end(),
                         [&](const VariantPipelines& v) { return v.key == variant.get() && !v.variant.expired(); });
  if (it == variants_.end()) it = variants_.insert(variants_.end(), VariantPipelines{variant, variant.get(), {}});
  PipelineHandle& slot = it->pipelines[size_t(format)];
  if (slot) return slot;
  auto p = createPassPipeline(inst, *variant, format);
  if (!p) return p.error();
  slot = *p;
  return slot;
}

Status Executor::createObjects(EffectInstance& inst, Format intermediateFormat) {
  EffectObjects& objects = inst.objects;
  const EffectDescription& d = inst.def->desc;
  madePipelines_.clear();  // released with `objects` on failure, kept by it on success
  auto fail = [&](Error e) -> Status {
    release(objects);
    return e;
  };
  for (size_t i = 0; i < d.resources.size(); ++i) {
    const ResourceDesc& r = d.resources[i];
    EffectObjects::Resource res;
    res.generator = findGenerator(r.generator);
    res.format = r.format;
    objects.resources.push_back(std::move(res));
    if (!r.fileParam.empty()) {
      const size_t param = size_t(std::find_if(d.params.begin(), d.params.end(),
                                               [&](const ParamDesc& p) { return p.name == r.fileParam; }) -
                                  d.params.begin());
      if (auto s = loadFileResource(inst, i, inst.paths[param]); !s) return fail(s.error());
      continue;
    }
    EffectObjects::Resource& made = objects.resources.back();
    made.width = r.width, made.height = r.height;
    made.texels.assign(size_t(r.width) * r.height * 4, 0.0f);
    made.upload.assign(size_t(r.width) * r.height * bytesPerPixel(r.format), 0);
    auto tex = device_.createTexture({r.width, r.height, r.format});
    if (!tex) return fail(tex.error());
    made.texture = *tex;
  }
  if (auto s = prepareResources(inst); !s) return fail(s.error());
  objects.pipelines.assign(inst.def->passes.size(), {});
  objects.history.assign(inst.def->passes.size(), {});
  for (size_t i = 0; i < inst.def->passes.size(); ++i) {
    const CompiledPass& cp = inst.def->passes[i];
    auto p = pipelineFor(inst, i, cp.desc.format.value_or(intermediateFormat));
    if (!p) return fail(p.error());
  }
  return okStatus();
}

}  // namespace postfx
