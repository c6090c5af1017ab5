// Effect parameters: declared by an effect description (type, default, range),
// set and read by name, checked on every write.
#pragma once

#include <array>
#include <cstdint>
#include <string>
#include <string_view>
#include <variant>
#include <vector>

#include "postfx/error.hpp"
#include "postfx/export.hpp"

namespace postfx {

// File: a path (std::string) to a table a resource of the effect is read
// from (the lut effect's .cube or PNG file); no cbuffer member, no range.
enum class ParamType : uint8_t { Float, Float2, Float3, Float4, Int, Bool, Enum, Float4x4, File };
POSTFX_CORE_API std::string_view toString(ParamType type);
POSTFX_CORE_API int componentCount(ParamType type);  // 1 for scalars, bools and enums; 16 for float4x4

// The most components a parameter has (float4x4).
inline constexpr int kMaxParamComponents = 16;

// A value as the host passes it. Float parameters accept double (or int64_t);
// FloatN accept std::array<double, N>; Float4x4 accepts std::array<double, 16>
// holding m[row][col] row by row (element 4·row + col), m being the matrix of
// the maths: HLSL's mul(m, v) is m·v; Int accepts int64_t; Bool accepts bool;
// Enum accepts the choice's name.
using ParamValue = std::variant<bool, int64_t, double, std::array<double, 2>, std::array<double, 3>,
                                std::array<double, 4>, std::string, std::array<double, 16>>;
POSTFX_CORE_API std::string toString(const ParamValue& value);

// Normalised storage of one parameter's value: components (Enum: the index;
// Float4x4: m[row][col] at 4·row + col). Unused components are 0. A File
// parameter's path is not a number: the chain keeps it beside the components
// (all 0).
using ParamComponents = std::array<double, kMaxParamComponents>;

// Every component set to `v`.
constexpr ParamComponents broadcastComponents(double v) {
  ParamComponents c{};
  for (double& x : c) x = v;
  return c;
}

struct ParamDesc {
  std::string name;         // also the name of its cbuffer member
  ParamType type = ParamType::Float;
  ParamComponents defaultValue{};  // components; Enum: index of the default choice
  ParamComponents min = broadcastComponents(-1e30);  // per component, inclusive
  ParamComponents max = broadcastComponents(1e30);
  std::vector<std::string> choices;  // Enum only; stored in the cbuffer as int index
  std::string defaultPath;           // File only: the default path ("" : the built-in table)
  std::string description;
};

// Checks `value` against `desc`: WrongType or OutOfRange naming the parameter.
// (A File parameter takes a string of at most kMaxParamPathLength bytes; its
// components are all 0.)
POSTFX_CORE_API Result<ParamComponents> checkParam(const ParamDesc& desc, const ParamValue& value);
inline constexpr size_t kMaxParamPathLength = 4096;
// The value of `components` (a File parameter: its default path).
POSTFX_CORE_API ParamValue toValue(const ParamDesc& desc, const ParamComponents& components);
// Parses text such as "0.3", "1,0.5,0", "true", "yiq" for `desc`; a float4x4
// is 16 comma-separated numbers, row by row.
POSTFX_CORE_API Result<ParamValue> parseParamText(const ParamDesc& desc, std::string_view text);

// Name/value pairs given at insert time, applied over the defaults.
using ParamOverrides = std::vector<std::pair<std::string, ParamValue>>;

}  // namespace postfx
