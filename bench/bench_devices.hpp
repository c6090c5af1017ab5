// The backends a benchmark runs on: "vulkan" (lavapipe, headless, no
// validation layer), "gl-spirv" and "gl-glsl" (llvmpipe through OSMesa, one
// context each, GL_ARB_gl_spirv or SPIRV-Cross GLSL), made by postfx::headless.
// Created on first use, so a --benchmark_filter that skips a backend never
// creates it; released by releaseBackends() before main returns (Mesa tears
// its state down at exit, after which OSMesa calls crash).
#pragma once

#include <string>
#include <vector>

#include "postfx/device.hpp"
#include "postfx/error.hpp"
#include "postfx/support/headless.hpp"

namespace postfx::bench {

// device() makes a GL backend's context current on the calling thread first
// (every GL call must be made with that context current); name() is the
// headless name.
using Backend = headless::HeadlessDevice;

// Every backend this build has, in the order the benchmarks list them.
std::vector<std::string> backendNames();
// The shared backend of that name, created on first use.
Result<Backend*> backend(const std::string& name);
void releaseBackends();

}  // namespace postfx::bench
