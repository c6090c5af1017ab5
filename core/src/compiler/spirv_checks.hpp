// SPIR-V passes of the compiler path: SPIRV-Tools validation, legalisation and
// optimisation, and postfx's own lint for what its backends cannot run.
#pragma once

#include <cstdint>
#include <string>
#include <vector>

#include "postfx/compiler.hpp"

namespace postfx {

Status validateSpirv(const std::vector<uint32_t>& words, const std::string& path);
// HLSL from glslang needs legalisation (e.g. textures passed to functions).
Status legalizeSpirv(std::vector<uint32_t>& words, const std::string& path);
// Before legalisation (which fully unrolls every [unroll] loop it can count):
// refuses a shader whose [unroll] loops would unroll more than
// kMaxUnrollIterations iterations in all, nesting multiplied, located at the
// [unroll] that passes it in `source` (unroll_bound.cpp). spirv-opt's time
// grows faster than linearly: 256 iterations 0.4 s, 1024 3 s, 4096 ~45 s on
// this project's CI machine; fxc's own unroll limit is 1024 too.
inline constexpr uint32_t kMaxUnrollIterations = 1024;
Status checkUnrollBounds(const std::vector<uint32_t>& words, const std::string& path, const std::string& source);
Status optimizeSpirv(std::vector<uint32_t>& words, const std::string& path);

// Rejects modules that compile and validate but that a postfx backend would
// run wrongly or not at all (docs/platform-notes.md lists the silent GL traps):
// push constants, separate images/samplers, storage resources, descriptor sets
// other than 0, bindings off the convention, fragment I/O the full-screen
// vertex shader cannot feed.
// effectInterface: also the pass-interface checks (CompileOptions::effectInterface).
Status lintSpirv(const std::vector<uint32_t>& words, ShaderStage stage, const std::string& path,
                 bool effectInterface = true);

}  // namespace postfx
