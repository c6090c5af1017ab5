// The shared SPIR-V, seen from GL: structural checks, the private patches the
// GL backend applies to its copy, reflection against the binding convention,
// and SPIRV-Cross translation to GLSL 450 for the GLSL path.
#pragma once

#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "postfx/error.hpp"

namespace postfx::gl {

enum class Stage { Vertex, Fragment };
const char* stageName(Stage stage);

// A copy of the words adapted to GL (see the comments on each patch in
// gl_spirv.cpp). `patched` (optional) counts the words changed.
std::vector<uint32_t> patchForGl(std::span<const uint32_t> words, Stage stage, int* patched = nullptr);

struct ModuleCheck {
  Stage stage;
  const std::string& entry;
  uint32_t textureCount;
  uint32_t uniformBytes;
  const std::string& label;  // "'debugName'"
};

// Reflects the patched words: the entry point exists for the stage and every
// resource it uses follows the binding convention (BindingError otherwise).
// With emitGlsl, also returns the module as "#version 450" core GLSL (entry
// renamed to main, explicit bindings and locations kept); else "".
Result<std::string> inspectModule(const std::vector<uint32_t>& words, const ModuleCheck& check,
                                  bool emitGlsl);

}  // namespace postfx::gl
