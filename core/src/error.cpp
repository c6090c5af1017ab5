#include "postfx/error.hpp"

namespace postfx {

const char* toString(ErrorCode code) {
  switch (code) {
    case ErrorCode::UnknownEffect: return "UnknownEffect";
    case ErrorCode::FileNotFound: return "FileNotFound";
    case ErrorCode::WrongExtension: return "WrongExtension";
    case ErrorCode::ParseError: return "ParseError";
    case ErrorCode::CompileError: return "CompileError";
    case ErrorCode::LintError: return "LintError";
    case ErrorCode::BindingError: return "BindingError";
    case ErrorCode::UnknownParameter: return "UnknownParameter";
    case ErrorCode::WrongType: return "WrongType";
    case ErrorCode::OutOfRange: return "OutOfRange";
    case ErrorCode::InvalidHandle: return "InvalidHandle";
    case ErrorCode::InvalidArgument: return "InvalidArgument";
    case ErrorCode::BackendError: return "BackendError";
    case ErrorCode::Unsupported: return "Unsupported";
    case ErrorCode::DeviceLost: return "DeviceLost";
  }
  return "Unknown";
}

std::string Error::describe() const {
  std::string out;
  if (!where.file.empty()) {
    out += where.file;
    if (where.line > 0) {
      out += ':' + std::to_string(where.line);
      if (where.column > 0) out += ':' + std::to_string(where.column);
    }
    out += ": ";
  }
  out += "error[";
  out += toString(code);
  out += "]: ";
  out += message;
  return out;
}

Error makeError(ErrorCode code, std::string message, SourceLocation where) {
  return Error{code, std::move(message), std::move(where)};
}

}  // namespace postfx
