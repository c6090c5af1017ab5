// Errors are values: every fallible call returns Result<T>, never throws across
// the public API, and names what failed and where (file:line:col when a file is
// involved).
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <variant>

#include "postfx/export.hpp"

namespace postfx {

enum class ErrorCode {
  UnknownEffect,      // no built-in and no file on the search path has this name
  FileNotFound,       // a named file does not exist
  WrongExtension,     // a file exists but its extension is not the expected one
  ParseError,         // an effect file is not valid JSON or not the documented schema
  CompileError,       // HLSL/GLSL failed to compile (location is the shader's)
  LintError,          // SPIR-V compiled but violates what a backend can run
  BindingError,       // binding convention violated (register / cbuffer layout)
  UnknownParameter,   // no parameter of that name
  WrongType,          // parameter value of the wrong type
  OutOfRange,         // parameter value outside [min, max] or not an enum choice
  InvalidHandle,      // handle not (or no longer) in this chain / device
  InvalidArgument,    // bad size, format, or call sequence
  BackendError,       // the graphics API reported a failure
  Unsupported,        // the device cannot do what was asked
  DeviceLost,         // the device (or GL context) was lost: it, and every chain on it, refuse
                      // all further work; the host destroys them and creates new ones
};

POSTFX_CORE_API const char* toString(ErrorCode code);

struct SourceLocation {
  std::string file;  // empty when the error is not tied to a file
  int line = 0;      // 1-based; 0 = unknown
  int column = 0;    // 1-based; 0 = unknown
};

struct Error {
  ErrorCode code = ErrorCode::InvalidArgument;
  std::string message;    // one line, human readable, names the offending thing
  SourceLocation where;   // optional

  // "file:line:col: error[Code]: message" (parts omitted when unknown).
  POSTFX_CORE_API std::string describe() const;
};

POSTFX_CORE_API Error makeError(ErrorCode code, std::string message, SourceLocation where = {});

// A minimal expected<T, Error>. Access to value() on an error is a programming
// error (asserts); check ok() first.
template <typename T>
class [[nodiscard]] Result {
 public:
  Result(T value) : v_(std::move(value)) {}           // NOLINT: implicit by design
  Result(Error error) : v_(std::move(error)) {}       // NOLINT
  bool ok() const { return v_.index() == 0; }
  explicit operator bool() const { return ok(); }
  T& value() & { return std::get<0>(v_); }
  const T& value() const& { return std::get<0>(v_); }
  // On a temporary, value() and * move the value out, so that
  // `for (auto& x : *f())` does not iterate a destroyed temporary.
  T value() && { return std::get<0>(std::move(v_)); }
  T* operator->() { return &std::get<0>(v_); }
  const T* operator->() const { return &std::get<0>(v_); }
  T& operator*() & { return value(); }
  const T& operator*() const& { return value(); }
  T operator*() && { return std::get<0>(std::move(v_)); }
  const Error& error() const { return std::get<1>(v_); }

 private:
  std::variant<T, Error> v_;
};

struct Ok {};
using Status = Result<Ok>;
inline Status okStatus() { return Ok{}; }

}  // namespace postfx

// Propagate an error from an expression returning Result<...>.
#define POSTFX_TRY(expr)                                   \
  do {                                                     \
    auto postfx_try_result_ = (expr);                      \
    if (!postfx_try_result_.ok()) return postfx_try_result_.error(); \
  } while (0)
