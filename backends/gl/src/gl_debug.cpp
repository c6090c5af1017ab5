// KHR_debug capture: while a device lives, ERROR-type and HIGH-severity
// messages are collected (with what the device was doing), and every message
// is still handed on to the callback the host had installed.
#include <string>

#include "gl_device_impl.hpp"

namespace postfx::gl {
namespace {

const char* sourceName(GLenum source) {
  switch (source) {
    case GL_DEBUG_SOURCE_API: return "api";
    case GL_DEBUG_SOURCE_WINDOW_SYSTEM: return "window-system";
    case GL_DEBUG_SOURCE_SHADER_COMPILER: return "shader-compiler";
    case GL_DEBUG_SOURCE_THIRD_PARTY: return "third-party";
    case GL_DEBUG_SOURCE_APPLICATION: return "application";
    default: return "other";
  }
}

void APIENTRY onDebugMessage(GLenum source, GLenum type, GLuint id, GLenum severity,
                               GLsizei length, const GLchar* message, const void* userParam) {
  auto* capture = static_cast<DebugCapture*>(const_cast<void*>(userParam));
  if (type == GL_DEBUG_TYPE_ERROR || severity == GL_DEBUG_SEVERITY_HIGH) {
    if (capture->messages.size() + 1 == kMaxDebugMessages) {
      capture->messages.emplace_back("(further GL debug messages dropped)");
    }
    if (capture->messages.size() < kMaxDebugMessages) {
      std::string text = type == GL_DEBUG_TYPE_ERROR ? "GL error" : "GL high-severity message";
      text += " (";
      text += sourceName(source);
      text += ", id ";
      text += std::to_string(id);
      text += ")";
      if (capture->scope != nullptr) {
        text += " during ";
        text += capture->scope;
      }
      text += ": ";
      if (message != nullptr) {
        text += length >= 0 ? std::string(message, static_cast<size_t>(length)) : std::string(message);
      }
      while (!text.empty() && (text.back() == '\n' || text.back() == '\0')) text.pop_back();
      capture->messages.push_back(std::move(text));
    } else {
      ++capture->dropped;
    }
  }
  if (capture->prevCallback != nullptr) {
    capture->prevCallback(source, type, id, severity, length, message, capture->prevUserParam);
  }
}

}  // namespace

void installDebugCapture(const GlFunctions& gl, DebugCapture& capture) {
  capture.prevOutput = gl.IsEnabled(GL_DEBUG_OUTPUT);
  capture.prevSynchronous = gl.IsEnabled(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  void* fn = nullptr;
  void* user = nullptr;
  gl.GetPointerv(GL_DEBUG_CALLBACK_FUNCTION, &fn);
  gl.GetPointerv(GL_DEBUG_CALLBACK_USER_PARAM, &user);
  capture.prevCallback = reinterpret_cast<GLDEBUGPROC>(fn);
  capture.prevUserParam = user;
  // Synchronous, so a message arrives inside the call that caused it, on the
  // calling thread, while `scope` still names that call.
  gl.Enable(GL_DEBUG_OUTPUT);
  gl.Enable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  gl.DebugMessageCallback(&onDebugMessage, &capture);
  capture.installed = true;
}

void removeDebugCapture(const GlFunctions& gl, DebugCapture& capture) {
  if (!capture.installed) return;
  gl.DebugMessageCallback(capture.prevCallback, capture.prevUserParam);
  if (capture.prevSynchronous == GL_FALSE) gl.Disable(GL_DEBUG_OUTPUT_SYNCHRONOUS);
  if (capture.prevOutput == GL_FALSE) gl.Disable(GL_DEBUG_OUTPUT);
  capture.installed = false;
}

}  // namespace postfx::gl
