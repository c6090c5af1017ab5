#include <spirv-tools/libspirv.hpp>
#include <spirv-tools/optimizer.hpp>

#include "compiler/spirv_checks.hpp"

namespace postfx {
namespace {

constexpr spv_target_env kEnv = SPV_ENV_VULKAN_1_1;

spvtools::MessageConsumer collectInto(std::string& firstMessage) {
  return [&firstMessage](spv_message_level_t level, const char*, const spv_position_t&,
                         const char* message) {
    if (level <= SPV_MSG_ERROR && firstMessage.empty()) firstMessage = message;
  };
}

}  // namespace

Status validateSpirv(const std::vector<uint32_t>& words, const std::string& path) {
  spvtools::SpirvTools tools(kEnv);
  std::string message;
  tools.SetMessageConsumer(collectInto(message));
  if (!tools.Validate(words))
    return makeError(ErrorCode::LintError, "spirv-val rejected the module: " + message, {path, 0, 0});
  return okStatus();
}

Status legalizeSpirv(std::vector<uint32_t>& words, const std::string& path) {
  spvtools::Optimizer optimizer(kEnv);
  std::string message;
  optimizer.SetMessageConsumer(collectInto(message));
  optimizer.RegisterLegalizationPasses();
  std::vector<uint32_t> out;
  if (!optimizer.Run(words.data(), words.size(), &out))
    return makeError(ErrorCode::CompileError, "SPIR-V legalisation failed: " + message, {path, 0, 0});
  words.swap(out);
  return okStatus();
}

Status optimizeSpirv(std::vector<uint32_t>& words, const std::string& path) {
  spvtools::Optimizer optimizer(kEnv);
  std::string message;
  optimizer.SetMessageConsumer(collectInto(message));
  optimizer.RegisterPerformancePasses();
  std::vector<uint32_t> out;
  if (!optimizer.Run(words.data(), words.size(), &out))
    return makeError(ErrorCode::CompileError, "SPIR-V optimisation failed: " + message, {path, 0, 0});
  words.swap(out);
  return validateSpirv(words, path);
}

}  // namespace postfx
