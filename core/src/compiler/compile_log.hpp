// Turns a glslang info log into an Error located at file:line:col.
#pragma once

#include <string>

#include "postfx/compiler.hpp"

namespace postfx {

// glslang reports "ERROR: file:line: 'token' : message"; HLSL parse failures
// add "file(line): error at column N". The column is the quoted token's
// position in that source line when it can be found there, else glslang's
// column, else 0.
Error compileLogError(const std::string& log, const ShaderSource& source);

}  // namespace postfx
