// One effect in a chain: its definition, parameter values, whether it is
// enabled (what the planner reads, as an EffectState) and the device objects
// the executor made for it (EffectObjects).
#pragma once

#include <array>
#include <memory>
#include <string>
#include <vector>

#include "plan/effect_state.hpp"
#include "postfx/chain.hpp"
#include "postfx/generators.hpp"

namespace postfx {

// Made, used and released by the executor only.
struct EffectObjects {
  // Pipelines per pass, one per target format, made on first use.
  std::vector<std::array<PipelineHandle, 4>> pipelines;
  struct Resource {
    TextureHandle texture;
    const Generator* generator = nullptr;
    Format format = Format::RGBA16F;
    uint32_t width = 0, height = 0;  // the texture's size
    std::vector<float> texels;    // generator output (file-backed: the file's table), sized at insert
    std::vector<uint8_t> upload;  // bytes in `format`, sized at insert (file-backed: at each load)
    bool dirty = true;
  };
  std::vector<Resource> resources;  // indexed like the description's resources
  // Feedback ("previous" inputs): per pass that some pass reads as previous,
  // its output kept two frames deep. Indexed by pass; empty where unused.
  struct History {
    std::array<TextureHandle, 2> texture{};
    TextureDesc desc{};
  };
  std::vector<History> history;
  uint32_t current = 0;       // texture[current] is written this frame
  bool historyValid = false;  // texture[1 - current] holds a real frame
};

struct EffectInstance {
  EffectHandle handle;
  std::shared_ptr<const EffectDefinition> def;
  std::vector<ParamComponents> values;  // indexed like def->desc.params
  std::vector<std::string> paths;       // indexed like def->desc.params: each File parameter's path
  bool enabled = true;
  EffectObjects objects;

  EffectState state() const { return {handle.id, def.get(), &values, enabled}; }
};

}  // namespace postfx
