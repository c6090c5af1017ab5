// Reflection of the binding-0 cbuffer and texture slots with SPIRV-Cross, and
// the lint that enforces the binding convention.
#include <spirv_cross/spirv_cross.hpp>

#include "compiler/spirv_checks.hpp"
#include "postfx/device_checks.hpp"

namespace postfx {
namespace {

constexpr uint32_t kMaxTextureSlots = kMaxPassTextures;  // the one limit (device_checks.hpp)

UniformType uniformTypeOf(const spirv_cross::SPIRType& t) {
  using BT = spirv_cross::SPIRType::BaseType;
  if (t.array.empty() && t.basetype == BT::Float && t.columns == 4 && t.vecsize == 4 && t.width == 32)
    return UniformType::Float4x4;
  if (!t.array.empty() || t.columns != 1) return UniformType::Other;
  if (t.basetype == BT::Float) {
    switch (t.vecsize) {
      case 1: return UniformType::Float;
      case 2: return UniformType::Float2;
      case 3: return UniformType::Float3;
      case 4: return UniformType::Float4;
    }
  }
  if (t.vecsize == 1) {
    if (t.basetype == BT::Int) return UniformType::Int;
    if (t.basetype == BT::UInt) return UniformType::Uint;
    if (t.basetype == BT::Boolean) return UniformType::Bool;
  }
  return UniformType::Other;
}

// The OpSource language of a module (5 = HLSL, 2 = GLSL; 0 when absent).
uint32_t sourceLanguage(const std::vector<uint32_t>& words) {
  constexpr uint32_t kOpSource = 3;
  for (size_t i = 5; i < words.size();) {
    const uint32_t count = words[i] >> 16, opcode = words[i] & 0xffff;
    if (count == 0) break;
    if (opcode == kOpSource && count >= 2) return words[i + 1];
    i += count;
  }
  return 0;
}

// See UniformMember::matrixRowsContiguous. SPIR-V RowMajor stores the rows of
// the SPIR-V matrix M contiguously; glslang's HLSL matrix m is M transposed
// (HLSL row r = SPIR-V column r, mul(m, v) = OpVectorTimesMatrix), GLSL's is M.
bool matrixRowsContiguous(const spirv_cross::Compiler& compiler, uint32_t structType, uint32_t member,
                          bool hlsl) {
  const bool spirvRowMajor = compiler.has_member_decoration(structType, member, spv::DecorationRowMajor);
  return hlsl ? !spirvRowMajor : spirvRowMajor;
}

Error lintError(const std::string& path, const std::string& message) {
  return makeError(ErrorCode::LintError, message, {path, 0, 0});
}
Error bindingError(const std::string& path, const std::string& message) {
  return makeError(ErrorCode::BindingError, message, {path, 0, 0});
}

}  // namespace

Result<ShaderReflection> reflectShader(const std::vector<uint32_t>& spirv) {
  try {
    spirv_cross::Compiler compiler(spirv);
    const auto resources = compiler.get_shader_resources();
    ShaderReflection out;
    if (!resources.uniform_buffers.empty()) {
      const auto& ubo = resources.uniform_buffers.front();
      const auto& type = compiler.get_type(ubo.base_type_id);
      const bool hlsl = sourceLanguage(spirv) != 2;  // GLSL = 2; glslang's HLSL = 5
      out.uniformBytes = uint32_t(compiler.get_declared_struct_size(type));
      for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        UniformMember m;
        m.name = compiler.get_member_name(ubo.base_type_id, i);
        m.type = uniformTypeOf(compiler.get_type(type.member_types[i]));
        m.offset = compiler.type_struct_member_offset(type, i);
        m.size = uint32_t(compiler.get_declared_struct_member_size(type, i));
        if (m.type == UniformType::Float4x4)
          m.matrixRowsContiguous = matrixRowsContiguous(compiler, ubo.base_type_id, i, hlsl);
        out.uniforms.push_back(std::move(m));
      }
    }
    out.readsTexcoord = !resources.stage_inputs.empty();
    for (const auto& image : resources.sampled_images) {
      const uint32_t binding = compiler.get_decoration(image.id, spv::DecorationBinding);
      if (binding < 1 || binding > kMaxTextureSlots) continue;  // lint reports it
      const uint32_t slot = binding - 1;
      if (slot + 1 > out.textureSlots) out.textureSlots = slot + 1;
      if (out.textureNames.size() < out.textureSlots) out.textureNames.resize(out.textureSlots);
      out.textureNames[slot] = image.name;
    }
    return out;
  } catch (const std::exception& e) {
    return makeError(ErrorCode::LintError, std::string("SPIR-V reflection failed: ") + e.what());
  }
}

Status lintSpirv(const std::vector<uint32_t>& words, ShaderStage stage, const std::string& path,
                 bool effectInterface) {
  try {
    spirv_cross::Compiler compiler(words);
    const auto r = compiler.get_shader_resources();
    if (!r.push_constant_buffers.empty())
      return lintError(path, "push constants are not supported (they crash llvmpipe's GL at the "
                             "first draw): put parameters in 'cbuffer ... : register(b0)'");
    if (!r.separate_images.empty() || !r.separate_samplers.empty())
      return lintError(path, "texture '" +
                                 (r.separate_images.empty() ? r.separate_samplers[0].name
                                                            : r.separate_images[0].name) +
                                 "' is not combined with one sampler (on GL it would link and "
                                 "render black): sample each texture with a single SamplerState");
    if (!r.storage_buffers.empty() || !r.storage_images.empty() || !r.atomic_counters.empty() ||
        !r.subpass_inputs.empty())
      return lintError(path, "storage buffers/images, atomic counters and subpass inputs are not "
                             "supported by postfx passes");
    auto checkSet = [&](const spirv_cross::Resource& res) {
      return compiler.get_decoration(res.id, spv::DecorationDescriptorSet) == 0;
    };
    if (r.uniform_buffers.size() > 1)
      return bindingError(path, "only one cbuffer is allowed, at register(b0); found " +
                                    std::to_string(r.uniform_buffers.size()));
    for (const auto& ubo : r.uniform_buffers) {
      if (!checkSet(ubo) || compiler.get_decoration(ubo.id, spv::DecorationBinding) != 0)
        return bindingError(path, "cbuffer '" + ubo.name + "' must be at register(b0), space0");
    }
    for (const auto& ubo : r.uniform_buffers) {
      if (!effectInterface) break;  // host shaders: matrices and arrays are theirs to lay out
      // Members must sit where std140 would put them too, or the GL GLSL path
      // (SPIRV-Cross) cannot express the block: vec2 on 8 bytes, vec3/vec4 on 16.
      const auto& type = compiler.get_type(ubo.base_type_id);
      for (uint32_t i = 0; i < type.member_types.size(); ++i) {
        const auto& mt = compiler.get_type(type.member_types[i]);
        const std::string name = compiler.get_member_name(ubo.base_type_id, i);
        const UniformType ut = uniformTypeOf(mt);
        if (ut == UniformType::Other)
          return bindingError(path, "cbuffer member '" + name + "': parameters are scalars, vectors or float4x4 "
                                    "(float, float2..4, float4x4, int, uint, bool), not arrays, other matrices or structs");
        if (ut == UniformType::Float4x4 && compiler.type_struct_member_matrix_stride(type, i) != 16)
          return bindingError(path, "cbuffer member '" + name + "': a float4x4 needs a matrix stride of 16 bytes");
        const uint32_t offset = compiler.type_struct_member_offset(type, i);
        const uint32_t align = ut == UniformType::Float4x4 ? 16 : mt.vecsize == 1 ? 4 : mt.vecsize == 2 ? 8 : 16;
        if (offset % align != 0)
          return bindingError(path, "cbuffer member '" + name + "' lands at offset " + std::to_string(offset) +
                                    ", which GLSL's std140 cannot express (a " + std::to_string(mt.vecsize) +
                                    "-vector needs a multiple of " + std::to_string(align) +
                                    "): reorder the members, e.g. put float3/float4 first");
      }
    }
    for (const auto& image : r.sampled_images) {
      const uint32_t binding = compiler.get_decoration(image.id, spv::DecorationBinding);
      if (!checkSet(image) || binding < 1 || binding > kMaxTextureSlots)
        return bindingError(path, "texture '" + image.name + "' must be at register(t0) .. register(t" +
                                      std::to_string(kMaxTextureSlots - 1) + "), space0");
    }
    if (stage == ShaderStage::Fragment && effectInterface) {
      for (const auto& in : r.stage_inputs) {
        const auto& t = compiler.get_type(in.type_id);
        const uint32_t location = compiler.get_decoration(in.id, spv::DecorationLocation);
        if (location != 0 || t.basetype != spirv_cross::SPIRType::Float || t.vecsize != 2)
          return lintError(path, "fragment input '" + in.name + "': the full-screen vertex shader "
                                 "provides only 'float2 : TEXCOORD0' (and SV_Position)");
      }
      if (r.stage_outputs.size() != 1)
        return lintError(path, "a pass writes exactly one 'float4 : SV_Target0'; found " +
                                   std::to_string(r.stage_outputs.size()) + " outputs");
      const auto& out = r.stage_outputs[0];
      const auto& t = compiler.get_type(out.type_id);
      if (compiler.get_decoration(out.id, spv::DecorationLocation) != 0 ||
          t.basetype != spirv_cross::SPIRType::Float || t.vecsize != 4)
        return lintError(path, "the pass output must be 'float4 : SV_Target0'");
    }
    return okStatus();
  } catch (const std::exception& e) {
    return lintError(path, std::string("SPIR-V could not be parsed for lint: ") + e.what());
  }
}

}  // namespace postfx
