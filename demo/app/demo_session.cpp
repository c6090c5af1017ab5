#include "app/demo_session.hpp"

#include "postfx/support/effect_spec.hpp"
#include "scene/gltf_loader.hpp"

#ifndef POSTFX_DEMO_BUNDLED_SCENE
#define POSTFX_DEMO_BUNDLED_SCENE "postfx_demo.gltf"
#endif

namespace postfx::demo {

std::string bundledScenePath() { return POSTFX_DEMO_BUNDLED_SCENE; }

BufferSet buffersFor(const PlanInputs& inputs) {
  BufferSet b;
  b.depth = inputs.depth;
  b.normals = inputs.normals;
  b.velocity = inputs.velocity;
  b.masks = inputs.masks;
  return b;
}

Result<std::unique_ptr<DemoSession>> DemoSession::create(const DemoArgs& args, DemoBackend& backend) {
  std::unique_ptr<DemoSession> s(new DemoSession(args, backend));
  auto scene = loadGltf(args.scene.empty() ? bundledScenePath() : args.scene);
  if (!scene) return scene.error();
  s->scene_ = std::move(*scene);
  auto builder = FrameBuilder::create(s->scene_);
  if (!builder) return builder.error();
  s->builder_ = std::make_unique<FrameBuilder>(std::move(*builder));
  POSTFX_TRY(backend.setScene(s->builder_->renderScene()));

  for (const auto& dir : args.searchPaths) s->registry_.addSearchPath(dir);
  ChainOptions options;
  options.outputFormat = Format::RGBA8_SRGB;  // what the frames are written / shown as
  s->chain_ = std::make_unique<Chain>(backend.device(), s->registry_, options);
  std::vector<support::EffectSpec> specs = args.effects;
  if (!args.preset.empty()) {
    auto preset = support::loadChainPreset(args.preset);
    if (!preset) return preset.error();
    specs.insert(specs.end(), preset->begin(), preset->end());
  }
  POSTFX_TRY(support::insertEffectSpecs(*s->chain_, s->registry_, specs));
  for (const ChainEntry& e : s->chain_->effects()) s->handles_.push_back(e.handle);
  POSTFX_TRY(s->chainChanged());
  return s;
}

Status DemoSession::chainChanged() {
  auto plan = chain_->plan(TextureDesc{args_.width, args_.height, kColorFormat});
  if (!plan) return plan.error();
  buffers_ = buffersFor(plan->inputs);
  return okStatus();
}

Result<FrameResult> DemoSession::frame(double time, double dt) {
  FrameOptions options;
  options.aspect = float(args_.width) / float(args_.height);
  options.stillScene = args_.stillScene;
  options.stillCamera = args_.stillCamera;
  options.shading.mode = args_.shading;
  builder_->frame(time, dt, options, frame_);
  return backend_.frame(frame_, buffers_, args_.width, args_.height, *chain_, time, dt);
}

}  // namespace postfx::demo
