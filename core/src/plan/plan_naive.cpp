// ChainOptions::naive: the baseline a planning library is compared with
// (docs/benchmarks.md). Its meaning lives in three places, all keyed on the
// flag: the options it implies (here), no target sharing (plan_targets.cpp),
// and no pass shared between effects (wherever sharing is planned).
#include "plan/planner.hpp"

namespace postfx {

ChainOptions effectiveOptions(const ChainOptions& options) {
  ChainOptions o = options;
  if (!o.naive) return o;
  o.fuse = false;                         // every effect its own passes
  o.cull = false;                         // identity effects and unread passes run too
  o.intermediateFormat = Format::RGBA16F; // each effect's output as a separate chain would write it
  return o;
}

}  // namespace postfx
