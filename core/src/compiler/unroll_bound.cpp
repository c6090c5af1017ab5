// The [unroll] bound: spirv-opt's legalisation fully unrolls every loop
// marked Unroll whose trip count it can compute, however large (100,000
// iterations kept it busy for minutes, cloning blocks). Before legalisation,
// this reads each marked loop's count from the module glslang produced and
// refuses the shader when a loop, times the marked loops around it, would
// pass kMaxUnrollIterations, or all of them together would.
//
// What it reads: the canonical shape glslang gives an HLSL `for`: the loop
// header's (or the next block's) conditional branch on a comparison between
// a counter and a bound, where the counter is a variable whose last store
// before the loop is a constant, and the bound a constant or a variable
// stored once with a constant. The count is |bound − start| (+1 for <=, >=):
// exact for steps of ±1, an upper bound for larger steps. A loop it cannot
// read is left to the optimiser.
#include <algorithm>
#include <cmath>
#include <cstring>
#include <map>
#include <optional>

#include "compiler/spirv_checks.hpp"

namespace postfx {
namespace {

enum Op : uint32_t {
  kOpTypeInt = 21, kOpTypeFloat = 22, kOpConstant = 43, kOpLoad = 61, kOpStore = 62, kOpINotEqual = 171,
  kOpUGreaterThan = 172, kOpSGreaterThan = 173, kOpUGreaterThanEqual = 174, kOpSGreaterThanEqual = 175,
  kOpULessThan = 176, kOpSLessThan = 177, kOpULessThanEqual = 178, kOpSLessThanEqual = 179, kOpFOrdLessThan = 184,
  kOpFOrdGreaterThan = 186, kOpFOrdLessThanEqual = 188, kOpFOrdGreaterThanEqual = 190, kOpLoopMerge = 246,
  kOpLabel = 248, kOpBranch = 249, kOpBranchConditional = 250,
};
constexpr uint32_t kLoopControlUnroll = 0x1;

struct Instruction {
  uint32_t op = 0;
  size_t at = 0;                  // index in the instruction list
  std::vector<uint32_t> operands;  // words after the opcode word
};

bool inclusive(uint32_t op) {
  return op == kOpUGreaterThanEqual || op == kOpSGreaterThanEqual || op == kOpULessThanEqual ||
         op == kOpSLessThanEqual || op == kOpFOrdLessThanEqual || op == kOpFOrdGreaterThanEqual;
}
bool comparison(uint32_t op) {
  return (op >= kOpINotEqual && op <= kOpSLessThanEqual) || op == kOpFOrdLessThan || op == kOpFOrdGreaterThan ||
         op == kOpFOrdLessThanEqual || op == kOpFOrdGreaterThanEqual;
}

class Module {
 public:
  explicit Module(const std::vector<uint32_t>& words) {
    for (size_t i = 5; i < words.size();) {
      const uint32_t count = words[i] >> 16;
      if (count == 0 || i + count > words.size()) break;
      Instruction in{words[i] & 0xffffu, list_.size(), {words.begin() + long(i) + 1, words.begin() + long(i + count)}};
      index(in);
      list_.push_back(std::move(in));
      i += count;
    }
  }

  const std::vector<Instruction>& list() const { return list_; }
  size_t labelAt(uint32_t id) const { auto it = labels_.find(id); return it == labels_.end() ? SIZE_MAX : it->second; }
  const Instruction* def(uint32_t id) const { auto it = defs_.find(id); return it == defs_.end() ? nullptr : &list_[it->second]; }

  std::optional<double> constant(uint32_t id) const {
    auto it = constants_.find(id);
    if (it == constants_.end()) return std::nullopt;
    return it->second;
  }
  // The value of `id` if it is a constant, or a load of a variable stored
  // exactly once, with a constant.
  std::optional<double> fixedValue(uint32_t id) const {
    if (auto c = constant(id)) return c;
    const Instruction* d = def(id);
    if (!d || d->op != kOpLoad) return std::nullopt;
    auto s = stores_.find(d->operands[2]);
    if (s == stores_.end() || s->second.size() != 1) return std::nullopt;
    return constant(list_[s->second[0]].operands[1]);
  }
  // The constant last stored to the variable `id` loads from, before `before`.
  std::optional<double> startValue(uint32_t id, size_t before) const {
    const Instruction* d = def(id);
    if (!d || d->op != kOpLoad) return std::nullopt;
    auto s = stores_.find(d->operands[2]);
    if (s == stores_.end()) return std::nullopt;
    std::optional<double> start;
    for (size_t at : s->second)
      if (at < before) start = constant(list_[at].operands[1]);
    return start;
  }

 private:
  void index(const Instruction& in) {
    const auto& o = in.operands;
    if (in.op == kOpLabel && !o.empty()) labels_[o[0]] = in.at;
    if (in.op == kOpTypeInt && o.size() >= 3) types_[o[0]] = {false, o[2] != 0};
    if (in.op == kOpTypeFloat && o.size() >= 2) types_[o[0]] = {true, true};
    if (in.op == kOpStore && o.size() >= 2) stores_[o[0]].push_back(in.at);
    if ((in.op == kOpConstant || in.op == kOpLoad || comparison(in.op)) && o.size() >= 2) defs_[o[1]] = in.at;
    if (in.op == kOpConstant && o.size() >= 3) {
      auto t = types_.find(o[0]);
      if (t == types_.end()) return;
      if (t->second.isFloat) {
        float f;
        std::memcpy(&f, &o[2], sizeof f);
        constants_[o[1]] = double(f);
      } else {
        constants_[o[1]] = t->second.isSigned ? double(int32_t(o[2])) : double(o[2]);
      }
    }
  }

  struct NumberType {
    bool isFloat = false, isSigned = false;
  };
  std::vector<Instruction> list_;
  std::map<uint32_t, size_t> labels_, defs_;
  std::map<uint32_t, NumberType> types_;
  std::map<uint32_t, double> constants_;
  std::map<uint32_t, std::vector<size_t>> stores_;  // variable → its stores, in order
};

// The iteration count of the marked loop whose OpLoopMerge is `merge`, or
// nullopt when its shape is not the one read here.
std::optional<double> tripCount(const Module& m, const Instruction& merge) {
  const auto& list = m.list();
  size_t i = merge.at + 1;
  if (i < list.size() && list[i].op == kOpBranch) {  // header → condition block
    i = m.labelAt(list[i].operands[0]);
    while (i < list.size() && list[i].op != kOpBranchConditional && list[i].op != kOpBranch) ++i;
  }
  if (i >= list.size() || list[i].op != kOpBranchConditional) return std::nullopt;
  const Instruction* cmp = m.def(list[i].operands[0]);
  if (!cmp || !comparison(cmp->op) || cmp->operands.size() < 4) return std::nullopt;
  const uint32_t a = cmp->operands[2], b = cmp->operands[3];
  for (auto [counter, bound] : {std::pair{a, b}, std::pair{b, a}}) {
    auto limit = m.fixedValue(bound);
    auto start = m.startValue(counter, merge.at);
    if (limit && start) return std::floor(std::fabs(*limit - *start)) + (inclusive(cmp->op) ? 1 : 0);
  }
  return std::nullopt;
}

// Line of the n-th "[unroll]" in `source` (0 when there are not n of them).
int unrollLine(const std::string& source, size_t n) {
  size_t at = 0;
  for (size_t k = 0;; ++k) {
    at = source.find("[unroll", at);
    if (at == std::string::npos) return 0;
    if (k == n) return 1 + int(std::count(source.begin(), source.begin() + long(at), '\n'));
    ++at;
  }
}

}  // namespace

Status checkUnrollBounds(const std::vector<uint32_t>& words, const std::string& path, const std::string& source) {
  const Module m(words);
  struct Open {
    size_t mergeLabel;
    double iterations;  // this loop's count times its marked parents'
  };
  std::vector<Open> open;
  size_t marked = 0;
  double unrolled = 0;  // iterations unrolled so far, nesting multiplied
  for (const Instruction& in : m.list()) {
    while (!open.empty() && in.at >= open.back().mergeLabel) open.pop_back();
    if (in.op != kOpLoopMerge || in.operands.size() < 3 || !(in.operands[2] & kLoopControlUnroll)) continue;
    const size_t nth = marked++;
    const double parents = open.empty() ? 1.0 : open.back().iterations;
    const std::optional<double> count = tripCount(m, in);
    const double total = parents * (count ? *count : 1.0);
    unrolled += count ? total : 0.0;
    if (count && unrolled > double(kMaxUnrollIterations))
      return makeError(ErrorCode::CompileError,
                       "[unroll] loop of " + std::to_string(int64_t(*count)) + " iterations" +
                           (parents > 1 ? " inside unrolled loops (" + std::to_string(int64_t(total)) + " in all)" : "") +
                           (unrolled > total ? ", after " + std::to_string(int64_t(unrolled - total)) +
                                                   " unrolled before it" : "") +
                           ": at most " + std::to_string(kMaxUnrollIterations) +
                           " iterations are unrolled per shader; drop [unroll] or shorten the loop",
                       {path, unrollLine(source, nth), 0});
    open.push_back({m.labelAt(in.operands[0]), total});
  }
  return okStatus();
}

}  // namespace postfx
