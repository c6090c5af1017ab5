#include "postfx/params.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace postfx {

std::string_view toString(ParamType type) {
  switch (type) {
    case ParamType::Float: return "float";
    case ParamType::Float2: return "float2";
    case ParamType::Float3: return "float3";
    case ParamType::Float4: return "float4";
    case ParamType::Int: return "int";
    case ParamType::Bool: return "bool";
    case ParamType::Enum: return "enum";
    case ParamType::Float4x4: return "float4x4";
    case ParamType::File: return "file";
  }
  return "?";
}

int componentCount(ParamType type) {
  switch (type) {
    case ParamType::Float2: return 2;
    case ParamType::Float3: return 3;
    case ParamType::Float4: return 4;
    case ParamType::Float4x4: return 16;
    default: return 1;
  }
}

std::string toString(const ParamValue& value) {
  std::ostringstream out;
  std::visit(
      [&out](const auto& v) {
        using T = std::decay_t<decltype(v)>;
        if constexpr (std::is_same_v<T, bool>) out << (v ? "true" : "false");
        else if constexpr (std::is_same_v<T, int64_t> || std::is_same_v<T, double> ||
                           std::is_same_v<T, std::string>)
          out << v;
        else
          for (size_t i = 0; i < v.size(); ++i) out << (i ? "," : "") << v[i];
      },
      value);
  return out.str();
}

namespace {

const char* valueTypeName(const ParamValue& v) {
  static const char* names[] = {"bool", "int", "float", "float2", "float3", "float4", "string", "float4x4"};
  return names[v.index()];
}

Error wrongType(const ParamDesc& d, const ParamValue& v) {
  return makeError(ErrorCode::WrongType, "parameter '" + d.name + "' is " +
                                             std::string(toString(d.type)) + ", got a " +
                                             valueTypeName(v) + " (" + toString(v) + ")");
}

}  // namespace

Result<ParamComponents> checkParam(const ParamDesc& d, const ParamValue& v) {
  ParamComponents c{};
  const int n = componentCount(d.type);
  switch (d.type) {
    case ParamType::Float:
      if (auto* x = std::get_if<double>(&v)) c[0] = *x;
      else if (auto* i = std::get_if<int64_t>(&v)) c[0] = double(*i);
      else return wrongType(d, v);
      break;
    case ParamType::Float2:
    case ParamType::Float3:
    case ParamType::Float4:
    case ParamType::Float4x4: {
      bool matched = false;
      std::visit(
          [&](const auto& a) {
            using T = std::decay_t<decltype(a)>;
            if constexpr (std::is_same_v<T, std::array<double, 2>> ||
                          std::is_same_v<T, std::array<double, 3>> ||
                          std::is_same_v<T, std::array<double, 4>> ||
                          std::is_same_v<T, std::array<double, 16>>) {
              if (int(a.size()) == n) {
                for (int i = 0; i < n; ++i) c[i] = a[i];
                matched = true;
              }
            }
          },
          v);
      if (!matched) return wrongType(d, v);
      break;
    }
    case ParamType::Int:
      if (auto* i = std::get_if<int64_t>(&v)) c[0] = double(*i);
      else return wrongType(d, v);
      break;
    case ParamType::Bool:
      if (auto* b = std::get_if<bool>(&v)) c[0] = *b ? 1.0 : 0.0;
      else return wrongType(d, v);
      break;
    case ParamType::File: {
      auto* s = std::get_if<std::string>(&v);
      if (!s) return wrongType(d, v);
      if (s->size() > kMaxParamPathLength || s->find('\0') != std::string::npos)
        return makeError(ErrorCode::OutOfRange, "parameter '" + d.name + "': a path of at most " +
                                                    std::to_string(kMaxParamPathLength) + " bytes without NUL");
      return ParamComponents{};
    }
    case ParamType::Enum: {
      auto* s = std::get_if<std::string>(&v);
      if (!s) return wrongType(d, v);
      for (size_t i = 0; i < d.choices.size(); ++i)
        if (d.choices[i] == *s) return ParamComponents{double(i)};
      std::string list;
      for (const auto& ch : d.choices) list += (list.empty() ? "" : ", ") + ch;
      return makeError(ErrorCode::OutOfRange,
                       "parameter '" + d.name + "' has no choice '" + *s + "' (choices: " + list + ")");
    }
  }
  if (d.type != ParamType::Bool) {
    for (int i = 0; i < n; ++i) {
      if (!std::isfinite(c[i]) || c[i] < d.min[i] || c[i] > d.max[i]) {
        std::ostringstream msg;
        msg << "parameter '" << d.name << "' = " << toString(v) << " is outside [" << d.min[i]
            << ", " << d.max[i] << "]";
        if (d.type == ParamType::Float4x4)
          msg << " in element [" << i / 4 << "][" << i % 4 << "] (row, column)";
        else if (n > 1)
          msg << " in component " << i;
        return makeError(ErrorCode::OutOfRange, msg.str());
      }
    }
  }
  return c;
}

ParamValue toValue(const ParamDesc& d, const ParamComponents& c) {
  switch (d.type) {
    case ParamType::Float: return c[0];
    case ParamType::Float2: return std::array<double, 2>{c[0], c[1]};
    case ParamType::Float3: return std::array<double, 3>{c[0], c[1], c[2]};
    case ParamType::Float4: return std::array<double, 4>{c[0], c[1], c[2], c[3]};
    case ParamType::Float4x4: return c;
    case ParamType::Int: return int64_t(c[0]);
    case ParamType::Bool: return c[0] != 0.0;
    case ParamType::File: return d.defaultPath;
    case ParamType::Enum: {
      const size_t i = size_t(c[0]);
      return i < d.choices.size() ? d.choices[i] : std::string();
    }
  }
  return c[0];
}

Result<ParamValue> parseParamText(const ParamDesc& d, std::string_view text) {
  auto bad = [&]() {
    return makeError(ErrorCode::WrongType, "parameter '" + d.name + "' is " +
                                               std::string(toString(d.type)) + ", cannot read '" +
                                               std::string(text) + "'");
  };
  auto number = [](std::string_view s, double& out) {
    while (!s.empty() && s.front() == ' ') s.remove_prefix(1);
    while (!s.empty() && s.back() == ' ') s.remove_suffix(1);
    const auto r = std::from_chars(s.data(), s.data() + s.size(), out);
    return r.ec == std::errc() && r.ptr == s.data() + s.size() && !s.empty();
  };
  switch (d.type) {
    case ParamType::Enum:
    case ParamType::File: return ParamValue(std::string(text));
    case ParamType::Bool:
      if (text == "true" || text == "1") return ParamValue(true);
      if (text == "false" || text == "0") return ParamValue(false);
      return bad();
    case ParamType::Int: {
      int64_t v = 0;
      const auto r = std::from_chars(text.data(), text.data() + text.size(), v);
      if (r.ec != std::errc() || r.ptr != text.data() + text.size() || text.empty()) return bad();
      return ParamValue(v);
    }
    case ParamType::Float: {
      double v = 0;
      if (!number(text, v)) return bad();
      return ParamValue(v);
    }
    default: {
      const int n = componentCount(d.type);
      ParamComponents c{};
      int count = 0;  // numbers read (past kMaxParamComponents only counted)
      size_t start = 0;
      for (;;) {
        const size_t comma = text.find(',', start);
        double x = 0;
        if (!number(text.substr(start, comma - start), x)) return bad();
        if (count < kMaxParamComponents) c[size_t(count)] = x;
        ++count;
        if (comma == std::string_view::npos) break;
        start = comma + 1;
      }
      if (count != n)
        return makeError(ErrorCode::WrongType, "parameter '" + d.name + "' is " + std::string(toString(d.type)) +
                                                   ", which takes " + std::to_string(n) + " comma-separated numbers (" +
                                                   std::to_string(count) + " given: '" + std::string(text) + "')");
      if (n == 2) return ParamValue(std::array<double, 2>{c[0], c[1]});
      if (n == 3) return ParamValue(std::array<double, 3>{c[0], c[1], c[2]});
      if (n == 4) return ParamValue(std::array<double, 4>{c[0], c[1], c[2], c[3]});
      return ParamValue(c);
    }
  }
}

}  // namespace postfx
