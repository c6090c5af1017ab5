// Fusion of consecutive per-pixel effects into one generated pass (filled in below).
#include "chain/chain_internal.hpp"

namespace postfx {

Result<int32_t> Chain::fusedProgramFor(const std::vector<uint32_t>&) {
  return makeError(ErrorCode::Unsupported, "fusion is not implemented yet");
}

}  // namespace postfx
