// Which declarations the shared libraries export. postfx is compiled with
// hidden visibility (-fvisibility=hidden -fvisibility-inlines-hidden): only
// what carries one of these macros is in a library's dynamic symbol table —
// the host API of the public headers. Everything else (the compiler, the
// planner, the executor, the backends' internals, the static glslang,
// SPIRV-Tools and SPIRV-Cross copied into the libraries) stays private to
// its library, so it cannot clash with a host's own copy of those libraries.
//
//   POSTFX_CORE_API    libpostfx_core    (postfx/*.hpp)
//   POSTFX_GL_API      libpostfx_gl      (postfx/gl/*.hpp)
//   POSTFX_VULKAN_API  libpostfx_vulkan  (postfx/vulkan/*.hpp)
//
// POSTFX_INTERNAL marks what an exported class declares for its own
// implementation only (private member functions, nested implementation
// types): members of an exported class would otherwise be exported too.
//
// On ELF "export" and "import" are the same attribute, so one definition
// serves the library's own build, its static in-tree variant and its users.
// A Windows build would define them as dllexport while building a library
// and dllimport otherwise, which is why each library has its own macro.
#pragma once

#if defined(__GNUC__) || defined(__clang__)
#define POSTFX_CORE_API __attribute__((visibility("default")))
#define POSTFX_GL_API __attribute__((visibility("default")))
#define POSTFX_VULKAN_API __attribute__((visibility("default")))
#define POSTFX_INTERNAL __attribute__((visibility("hidden")))
#else
#define POSTFX_CORE_API
#define POSTFX_GL_API
#define POSTFX_VULKAN_API
#define POSTFX_INTERNAL
#endif
