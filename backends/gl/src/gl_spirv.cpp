#include "gl_spirv.hpp"

#include <exception>
#include <string>

#include <spirv_glsl.hpp>

namespace postfx::gl {
namespace {

constexpr size_t kHeaderWords = 5;

spv::ExecutionModel modelOf(Stage stage) {
  return stage == Stage::Vertex ? spv::ExecutionModelVertex : spv::ExecutionModelFragment;
}

Error bindingError(const ModuleCheck& c, const std::string& what) {
  return makeError(ErrorCode::BindingError,
                   std::string("createPipeline ") + c.label + ": " + stageName(c.stage) + " " + what);
}

std::string resourceName(const spirv_cross::Compiler& compiler, const spirv_cross::Resource& r) {
  std::string name = r.name.empty() ? compiler.get_name(r.id) : r.name;
  return "'" + (name.empty() ? "_" + std::to_string(r.id) : name) + "'";
}

Status checkBindings(const spirv_cross::Compiler& compiler, const ModuleCheck& c) {
  const spirv_cross::ShaderResources res =
      compiler.get_shader_resources(compiler.get_active_interface_variables());
  if (!res.push_constant_buffers.empty()) {
    return bindingError(c, "shader uses push constants " +
                               resourceName(compiler, res.push_constant_buffers[0]) +
                               ": not supported (use cbuffer register(b0))");
  }
  if (!res.separate_images.empty() || !res.separate_samplers.empty()) {
    const auto& r = res.separate_images.empty() ? res.separate_samplers[0] : res.separate_images[0];
    return bindingError(c, "shader uses a separate texture/sampler " + resourceName(compiler, r) +
                               ": compile with --auto-sampled-textures (combined image samplers)");
  }
  const char* other = !res.storage_buffers.empty()   ? "a storage buffer"
                      : !res.storage_images.empty()  ? "a storage image"
                      : !res.subpass_inputs.empty()  ? "a subpass input"
                      : !res.atomic_counters.empty() ? "an atomic counter"
                      : !res.acceleration_structures.empty() ? "an acceleration structure"
                                                             : nullptr;
  if (other != nullptr) return bindingError(c, std::string("shader uses ") + other + ": not supported");

  for (const auto& r : res.uniform_buffers) {
    const uint32_t set = compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
    const uint32_t binding = compiler.get_decoration(r.id, spv::DecorationBinding);
    if (set != 0 || binding != 0) {
      return bindingError(c, "cbuffer " + resourceName(compiler, r) + " is at set " +
                                 std::to_string(set) + " binding " + std::to_string(binding) +
                                 ", expected set 0 binding 0 (register(b0))");
    }
    const size_t size = compiler.get_declared_struct_size(compiler.get_type(r.base_type_id));
    if (size > c.uniformBytes) {
      return bindingError(c, "cbuffer " + resourceName(compiler, r) + " is " + std::to_string(size) +
                                 " bytes but the pipeline's uniformBytes is " +
                                 std::to_string(c.uniformBytes));
    }
  }
  for (const auto& r : res.sampled_images) {
    const uint32_t set = compiler.get_decoration(r.id, spv::DecorationDescriptorSet);
    const uint32_t binding = compiler.get_decoration(r.id, spv::DecorationBinding);
    if (set != 0 || binding < 1 || binding > c.textureCount) {
      return bindingError(c, "texture " + resourceName(compiler, r) + " is at set " +
                                 std::to_string(set) + " binding " + std::to_string(binding) +
                                 ", expected set 0 binding 1.." + std::to_string(c.textureCount) +
                                 " (textureCount " + std::to_string(c.textureCount) + ")");
    }
    const spirv_cross::SPIRType& type = compiler.get_type(r.type_id);
    if (!type.array.empty() || type.image.dim != spv::Dim2D || type.image.arrayed || type.image.ms) {
      return bindingError(c, "texture " + resourceName(compiler, r) +
                                 " is not a single non-multisampled Texture2D");
    }
  }
  return okStatus();
}

}  // namespace

const char* stageName(Stage stage) { return stage == Stage::Vertex ? "vertex" : "fragment"; }

std::vector<uint32_t> patchForGl(std::span<const uint32_t> words, Stage stage, int* patched) {
  std::vector<uint32_t> out(words.begin(), words.end());
  int changes = 0;
  for (size_t i = kHeaderWords; i < out.size();) {
    const uint32_t count = out[i] >> 16;
    const auto op = static_cast<spv::Op>(out[i] & 0xffffu);
    if (count == 0) break;  // checkSpirvModule (device_checks) rejects this earlier
    // Patch 1 (fragment): `-V` emits ExecutionMode OriginUpperLeft, which
    // Mesa honours: gl_FragCoord.y would be H - row through our unflipped FBO.
    // OriginLowerLeft gives gl_FragCoord.y = row + 0.5, i.e. SV_Position
    // (0.5, 0.5) at memory row 0, column 0 — the same value as Vulkan.
    // (SPIRV-Cross 2021.01 drops the mode when writing GL GLSL, so the GLSL
    // path is lower-left either way; patching keeps both paths on one rule.)
    if (stage == Stage::Fragment && op == spv::OpExecutionMode && count >= 3 &&
        out[i + 2] == spv::ExecutionModeOriginUpperLeft) {
      out[i + 2] = spv::ExecutionModeOriginLowerLeft;
      ++changes;
    }
    // Patch 2 (vertex): BuiltIn VertexIndex/InstanceIndex are Vulkan's;
    // ARB_gl_spirv defines VertexId/InstanceId instead (Mesa accepts both,
    // other drivers need not). They are equal for glDrawArrays(.., 0, 3)
    // with no base instance, which is how every pass draws.
    if (stage == Stage::Vertex) {
      size_t builtinAt = 0;
      if (op == spv::OpDecorate && count == 4 && out[i + 2] == spv::DecorationBuiltIn) builtinAt = i + 3;
      if (op == spv::OpMemberDecorate && count == 5 && out[i + 3] == spv::DecorationBuiltIn) builtinAt = i + 4;
      if (builtinAt != 0 && out[builtinAt] == spv::BuiltInVertexIndex) {
        out[builtinAt] = spv::BuiltInVertexId;
        ++changes;
      } else if (builtinAt != 0 && out[builtinAt] == spv::BuiltInInstanceIndex) {
        out[builtinAt] = spv::BuiltInInstanceId;
        ++changes;
      }
    }
    // Stop at the first function: decorations and modes all precede it.
    if (op == spv::OpFunction) break;
    i += count;
  }
  if (patched != nullptr) *patched = changes;
  return out;
}

Result<std::string> inspectModule(const std::vector<uint32_t>& words, const ModuleCheck& c,
                                  bool emitGlsl) {
  const std::string prefix = std::string("createPipeline ") + c.label + ": " + stageName(c.stage);
  // SPIRV-Cross reports failures by throwing; nothing escapes this function.
  try {
    spirv_cross::CompilerGLSL compiler(words);
    bool found = false;
    for (const auto& e : compiler.get_entry_points_and_stages()) {
      if (e.name == c.entry && e.execution_model == modelOf(c.stage)) found = true;
    }
    if (!found) {
      return makeError(ErrorCode::InvalidArgument,
                       prefix + " SPIR-V has no " + stageName(c.stage) + " entry point '" + c.entry + "'");
    }
    compiler.set_entry_point(c.entry, modelOf(c.stage));
    POSTFX_TRY(checkBindings(compiler, c));
    if (!emitGlsl) return std::string();

    spirv_cross::CompilerGLSL::Options options;
    options.version = 450;
    options.es = false;
    options.vulkan_semantics = false;
    options.enable_420pack_extension = true;  // 450 has binding= natively anyway
    compiler.set_common_options(options);
    return compiler.compile();
  } catch (const std::exception& e) {
    return makeError(ErrorCode::BackendError, prefix + ": SPIRV-Cross failed: " + e.what());
  } catch (...) {
    return makeError(ErrorCode::BackendError, prefix + ": SPIRV-Cross failed");
  }
}

}  // namespace postfx::gl
