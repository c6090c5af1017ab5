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

namespace postfx {

enum class ParamType : uint8_t { Float, Float2, Float3, Float4, Int, Bool, Enum };
std::string_view toString(ParamType type);
int componentCount(ParamType type);  // 1 for scalars, bools and enums

// A value as the host passes it. Float parameters accept double (or int64_t);
// FloatN accept std::array<double, N>; Int accepts int64_t; Bool accepts bool;
// Enum accepts the choice's name.
using ParamValue = std::variant<bool, int64_t, double, std::array<double, 2>, std::array<double, 3>,
                                std::array<double, 4>, std::string>;
std::string toString(const ParamValue& value);

struct ParamDesc {
  std::string name;         // also the name of its cbuffer member
  ParamType type = ParamType::Float;
  std::array<double, 4> defaultValue{};  // components; Enum: index of the default choice
  std::array<double, 4> min{-1e30, -1e30, -1e30, -1e30};  // per component, inclusive
  std::array<double, 4> max{1e30, 1e30, 1e30, 1e30};
  std::vector<std::string> choices;  // Enum only; stored in the cbuffer as int index
  std::string description;
};

// Normalised storage of one parameter's value: components (Enum: the index).
using ParamComponents = std::array<double, 4>;

// Checks `value` against `desc`: WrongType or OutOfRange naming the parameter.
Result<ParamComponents> checkParam(const ParamDesc& desc, const ParamValue& value);
ParamValue toValue(const ParamDesc& desc, const ParamComponents& components);
// Parses text such as "0.3", "1,0.5,0", "true", "yiq" for `desc`.
Result<ParamValue> parseParamText(const ParamDesc& desc, std::string_view text);

// Name/value pairs given at insert time, applied over the defaults.
using ParamOverrides = std::vector<std::pair<std::string, ParamValue>>;

}  // namespace postfx
