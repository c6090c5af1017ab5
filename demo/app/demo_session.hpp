// One run of the demo, whatever it shows on: the loaded scene, the frame
// builder, the registry and chain, and the scene buffers the chain asks for.
// The chain is the source of truth: buffers() is the plan's `inputs`, read
// again whenever the chain changed (insert, toggle, a parameter that replans),
// so what the renderer draws follows the chain at run time.
#pragma once

#include <memory>
#include <string>
#include <vector>

#include "app/demo_args.hpp"
#include "postfx/chain.hpp"
#include "postfx/registry.hpp"
#include "render/demo_backend.hpp"
#include "scene/frame_builder.hpp"
#include "scene/scene_model.hpp"

namespace postfx::demo {

// The buffers a plan asks the renderer for (colour is always drawn).
BufferSet buffersFor(const PlanInputs& inputs);

class DemoSession {
 public:
  // Loads the scene (args.scene, or the bundled one), uploads it to `backend`,
  // and builds the chain from args.effects then args.preset. Errors name the
  // file and what is wrong; nothing is drawn then.
  static Result<std::unique_ptr<DemoSession>> create(const DemoArgs& args, DemoBackend& backend);

  // Renders frame `index` (scene time start + index / fps, dt = 1 / fps; or
  // dt = 0 when paused) with the buffers the chain asks for, and applies the chain.
  Result<FrameResult> frame(double time, double dt);

  Chain& chain() { return *chain_; }
  DemoBackend& backend() { return backend_; }
  const DemoArgs& args() const { return args_; }
  DemoArgs& args() { return args_; }
  // Re-reads the plan's inputs after the chain changed.
  Status chainChanged();
  const BufferSet& buffers() const { return buffers_; }
  const std::vector<EffectHandle>& effectHandles() const { return handles_; }

 private:
  DemoSession(const DemoArgs& args, DemoBackend& backend) : args_(args), backend_(backend) {}

  DemoArgs args_;
  DemoBackend& backend_;
  Scene scene_;
  std::unique_ptr<FrameBuilder> builder_;
  Registry registry_ = Registry::withBuiltins();
  std::unique_ptr<Chain> chain_;
  std::vector<EffectHandle> handles_;
  BufferSet buffers_;
  FrameDesc frame_;
};

// The bundled scene's path (generated at build time by postfx-demo-scene-gen).
std::string bundledScenePath();

}  // namespace postfx::demo
