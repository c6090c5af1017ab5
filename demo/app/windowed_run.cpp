#include <GLFW/glfw3.h>

#include <chrono>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <thread>

#include "app/demo_runs.hpp"
#include "app/demo_session.hpp"

namespace postfx::demo {

namespace {

int fail(const std::string& message) {
  std::cerr << "postfx-demo: " << message << "\n";
  return 1;
}

// Keys: 1-9 toggle effect N, Tab selects the effect +/- adjust (its first
// float parameter, by 10 %), C switches lit/cel shading, Space pauses, Esc quits.
struct Controls {
  DemoSession* session = nullptr;
  size_t selected = 0;
  bool paused = false;
  bool changed = false;  // the chain changed: re-read the plan's inputs
};

void adjustSelected(Controls& c, double factor) {
  auto& handles = c.session->effectHandles();
  if (handles.empty()) return;
  const EffectHandle h = handles[c.selected % handles.size()];
  auto params = c.session->chain().params(h);
  if (!params) return;
  for (const ParamDesc& p : *params) {
    if (p.type != ParamType::Float) continue;
    auto v = c.session->chain().param(h, p.name);
    if (!v) return;
    double x = std::get<double>(*v) * factor;
    if (x == 0.0 && factor > 1.0) x = 0.1;
    x = std::min(std::max(x, p.min[0]), p.max[0]);
    if (c.session->chain().setParam(h, p.name, x)) {
      std::cout << "postfx-demo: " << p.name << " = " << x << "\n";
      c.changed = true;
    }
    return;
  }
}

void onKey(GLFWwindow* window, int key, int, int action, int) {
  if (action != GLFW_PRESS) return;
  auto& c = *static_cast<Controls*>(glfwGetWindowUserPointer(window));
  auto& handles = c.session->effectHandles();
  if (key == GLFW_KEY_ESCAPE) glfwSetWindowShouldClose(window, GLFW_TRUE);
  if (key == GLFW_KEY_SPACE) c.paused = !c.paused;
  if (key == GLFW_KEY_C) {
    auto& shading = c.session->args().shading;
    shading = shading == Shading::Lit ? Shading::Cel : Shading::Lit;
  }
  if (key == GLFW_KEY_TAB && !handles.empty()) c.selected = (c.selected + 1) % handles.size();
  if (key == GLFW_KEY_EQUAL || key == GLFW_KEY_KP_ADD) adjustSelected(c, 1.1);
  if (key == GLFW_KEY_MINUS || key == GLFW_KEY_KP_SUBTRACT) adjustSelected(c, 1.0 / 1.1);
  if (key >= GLFW_KEY_1 && key <= GLFW_KEY_9) {
    const size_t i = size_t(key - GLFW_KEY_1);
    if (i < handles.size()) {
      auto on = c.session->chain().enabled(handles[i]);
      if (on && c.session->chain().setEnabled(handles[i], !*on)) {
        std::cout << "postfx-demo: effect " << i + 1 << (*on ? " off" : " on") << "\n";
        c.changed = true;
      }
    }
  }
}

// --hold-file: the last frame stays on screen (nothing more is rendered or
// presented) while PATH exists, so that another process can capture what
// reached the window system; removing PATH ends the run. A hold is bounded
// (120 s) so a capture tool that died cannot leave the demo running.
int holdLastFrame(GLFWwindow* window, const std::string& path) {
  {
    std::ofstream marker(path);
    marker << "postfx-demo: holding the last frame; remove this file to end\n";
    if (!marker) return fail("--hold-file '" + path + "': cannot be written");
  }
  const auto deadline = std::chrono::steady_clock::now() + std::chrono::seconds(120);
  std::error_code ec;
  while (std::filesystem::exists(path, ec) && !glfwWindowShouldClose(window)) {
    if (std::chrono::steady_clock::now() > deadline) {
      std::filesystem::remove(path, ec);
      return fail("--hold-file '" + path + "': still there after 120 s; ending the hold");
    }
    glfwPollEvents();
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
  }
  return 0;
}

}  // namespace

int runWindowed(const DemoArgs& args) {
  if (!glfwInit()) return fail("no window system (glfwInit failed: is DISPLAY set?); use --headless");
  struct Terminate { ~Terminate() { glfwTerminate(); } } terminate;
  if (args.backend == "gl") {
    glfwWindowHint(GLFW_CLIENT_API, GLFW_OPENGL_API);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MAJOR, 4);
    glfwWindowHint(GLFW_CONTEXT_VERSION_MINOR, 5);
    glfwWindowHint(GLFW_OPENGL_PROFILE, GLFW_OPENGL_CORE_PROFILE);
    glfwWindowHint(GLFW_OPENGL_DEBUG_CONTEXT, args.validation ? GLFW_TRUE : GLFW_FALSE);
  } else {
    if (!glfwVulkanSupported()) return fail("GLFW reports no Vulkan loader/ICD for windows");
    glfwWindowHint(GLFW_CLIENT_API, GLFW_NO_API);
  }
  glfwWindowHint(GLFW_RESIZABLE, GLFW_FALSE);
  GLFWwindow* window = glfwCreateWindow(int(args.width), int(args.height), "postfx-demo", nullptr, nullptr);
  if (!window) return fail("glfwCreateWindow failed (" + args.backend + ")");
  struct Destroy { GLFWwindow* w; ~Destroy() { glfwDestroyWindow(w); } } destroy{window};

  BackendOptions options;
  options.backend = args.backend;
  options.validation = args.validation;
  options.window = window;
  auto backend = createBackend(options);
  if (!backend) return fail(backend.error().describe());
  auto session = DemoSession::create(args, **backend);
  if (!session) return fail(session.error().describe());

  Controls controls;
  controls.session = session->get();
  glfwSetWindowUserPointer(window, &controls);
  glfwSetKeyCallback(window, onKey);

  const double dt = 1.0 / args.fps;
  double time = args.start;
  double msSum = 0.0;
  uint32_t frames = 0;
  while (!glfwWindowShouldClose(window) && (args.frames == 0 || frames < args.frames)) {
    glfwPollEvents();
    if (controls.changed) {
      controls.changed = false;
      if (auto s = (*session)->chainChanged(); !s) return fail(s.error().describe());
    }
    const auto t0 = std::chrono::steady_clock::now();
    auto result = (*session)->frame(time, controls.paused ? 0.0 : dt);
    if (!result) return fail(result.error().describe());
    const double ms = std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
    msSum += ms;
    if (!controls.paused) time += dt;
    if (args.frameTimes) std::printf("postfx-demo: frame %u %.4f ms\n", frames, ms);
    if (++frames % 30 == 0 || frames == args.frames) {
      std::printf("postfx-demo: %u frames, %.2f ms/frame (scene + chain + present), %u draw(s)\n", frames,
                  msSum / 30.0, (*backend)->stats().drawCalls);
      std::fflush(stdout);
      msSum = 0.0;
    }
  }
  if (args.validation) {
    const auto messages = (*backend)->debugMessages();
    for (const auto& m : messages) std::cerr << "postfx-demo: validation: " << m << "\n";
    if (!messages.empty()) return 1;
  }
  if (!args.holdFile.empty()) {
    if (int rc = holdLastFrame(window, args.holdFile); rc != 0) return rc;
  }
  std::cout << "postfx-demo: windowed run ended after " << frames << " frame(s)\n";
  return 0;
}

}  // namespace postfx::demo
