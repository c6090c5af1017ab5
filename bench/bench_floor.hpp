// The fetch floor of a single-effect case: the same number of texture reads,
// in the same number of passes, with the same output sizes and formats, each
// pass one straight-line run of Loads with constant weights — what the
// effect's fetches cost with nothing else around them. x_floor = effect /
// floor, both measured in the same run on the same backend.
//
// How a floor is made (at preparation time, when the case runs):
//   the effect's plan at the benchmark size (on a NullDevice) gives its
//   passes, their output sizes and formats; fetchesPerPixel (bench_fetches.cpp,
//   the counting rule) gives each pass's reads per output pixel; a repeated
//   pass (canny's hysteresis) runs as many times as the effect's case just
//   did on that backend (its bound if that case did not run). A .pfx with one
//   pass per planned pass, and one generated HLSL per (fetches, same size or
//   scaled), are written into the build tree (POSTFX_BENCH_FLOOR_DIR) and
//   loaded through the registry like any effect file.
// Floor pass k reads floor pass k−1 (the first the chain's input): one input
// each, whatever the effect's pass reads (scene buffers, histories, a second
// pass); its reads land in a ⌈√F⌉-wide window around the pixel (up to 64
// unrolled; above, a constant-bound loop of 16 unrolled reads a row).
#pragma once

#include <optional>
#include <string>

#include "bench_frame.hpp"

namespace postfx::bench {

// A parameter of the effect as planned (defaults with the case's overrides).
class ParamLookup {
 public:
  virtual ~ParamLookup() = default;
  virtual double number(const char* name) const = 0;     // int, float, bool; enum: its index
  virtual std::string text(const char* name) const = 0;  // enum: its choice; else the number
};

struct PassSizes {
  TextureDesc chainInput, previous, output;  // previous: the plan's previous pass (or the input)
};

// Reads per output pixel of `effect`'s pass `pass`; nullopt: no rule (a pass
// added since: the floor case then fails, naming it).
std::optional<uint32_t> fetchesPerPixel(const std::string& effect, const std::string& pass, const ParamLookup& param,
                                        const PassSizes& sizes);

// The floor case of a single-effect case (name "floor-<group>/...").
Case floorCase(const Case& effectCase);

// Writes the floor effect of `effectCase` at `size` and returns the .pfx path;
// `runs`: the runs of each repeated pass (0: its planned bound). Also returns
// the per-pass fetch counts in `summary` ("13+13").
Result<std::string> writeFloorEffect(const Case& effectCase, Size size, uint32_t runs, std::string& summary);

}  // namespace postfx::bench
