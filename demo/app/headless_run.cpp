#include <chrono>
#include <cstdio>
#include <filesystem>
#include <iostream>

#include "app/demo_runs.hpp"
#include "app/demo_session.hpp"
#include "app/frame_files.hpp"

namespace postfx::demo {

namespace {

int fail(const Error& e) {
  std::cerr << "postfx-demo: " << e.describe() << "\n";
  return 1;
}

std::string framePath(const std::string& dir, uint32_t index, const std::string& suffix) {
  char name[64];
  std::snprintf(name, sizeof(name), "frame_%04u%s", index, suffix.c_str());
  return (std::filesystem::path(dir) / name).string();
}

std::string names(const BufferSet& b) {
  std::string s = "color";
  if (b.depth) s += ",depth";
  if (b.normals) s += ",normals";
  if (b.velocity) s += ",velocity";
  if (b.masks) s += ",masks";
  return s;
}

Status dumpBuffers(DemoSession& session, uint32_t index) {
  const BufferSet& b = session.buffers();
  const struct { SceneBuffer which; bool on; int channels; } all[] = {
      {SceneBuffer::Color, true, 3},       {SceneBuffer::Depth, b.depth, 1},
      {SceneBuffer::Normals, b.normals, 3}, {SceneBuffer::Velocity, b.velocity, 3},
      {SceneBuffer::Masks, b.masks, 3}};
  std::vector<float> rgba;
  for (const auto& one : all) {
    if (!one.on) continue;
    POSTFX_TRY(session.backend().readBuffer(one.which, rgba));
    POSTFX_TRY(writePfm(framePath(session.args().out, index, std::string("_") + toString(one.which) + ".pfm"),
                        session.args().width, session.args().height, rgba, one.channels));
  }
  return okStatus();
}

}  // namespace

int runHeadless(const DemoArgs& args) {
  BackendOptions options;
  options.backend = args.backend;
  options.validation = args.validation;
  auto backend = createBackend(options);
  if (!backend) return fail(backend.error());
  auto session = DemoSession::create(args, **backend);
  if (!session) return fail(session.error());
  std::error_code ec;
  std::filesystem::create_directories(args.out, ec);
  if (ec) return fail(makeError(ErrorCode::FileNotFound, "cannot create '" + args.out + "': " + ec.message()));

  std::cout << "postfx-demo: " << (*backend)->name() << ", " << args.width << "x" << args.height << ", "
            << args.frames << " frame(s) at " << args.fps << " fps, buffers rendered: "
            << names((*session)->buffers()) << "\n";
  ContactSheet sheet(args.width, args.height);
  std::vector<uint8_t> rgba8;
  const double dt = 1.0 / args.fps;
  for (uint32_t i = 0; i < args.frames; ++i) {
    const auto t0 = std::chrono::steady_clock::now();
    auto result = (*session)->frame(args.start + double(i) * dt, dt);
    if (!result) return fail(result.error());
    const auto t1 = std::chrono::steady_clock::now();
    if (auto s = (*backend)->readOutput(*result, rgba8); !s) return fail(s.error());
    // Frames are pictures: opaque. (The colour buffer's alpha is the glow
    // mask, a renderer channel for bloom, not transparency.)
    for (size_t a = 3; a < rgba8.size(); a += 4) rgba8[a] = 255;
    if (auto s = writePngRgba8(framePath(args.out, i, ".png"), args.width, args.height, rgba8); !s)
      return fail(s.error());
    sheet.add(rgba8);
    if (args.dumpBuffers)
      if (auto s = dumpBuffers(**session, i); !s) return fail(s.error());
    const RenderStats& st = (*backend)->stats();
    std::cout << "frame " << i << ": " << std::chrono::duration<double, std::milli>(t1 - t0).count()
              << " ms (scene + chain), " << st.drawCalls << " draw(s)\n";
    for (const IterationReport& r : (*session)->chain().lastIterations())
      std::cout << "  " << r.pass << ": " << r.iterations << " run(s) of at most " << r.bound
                << (r.converged ? ", converged" : ", not converged") << "\n";
  }
  const std::string sheetPath = (std::filesystem::path(args.out) / "contact_sheet.png").string();
  if (auto s = sheet.write(sheetPath); !s) return fail(s.error());
  std::cout << "postfx-demo: frames in " << args.out << "/frame_*.png"
            << (args.dumpBuffers ? " (scene buffers: frame_*_<buffer>.pfm)" : "") << ", contact sheet "
            << sheetPath << "\n";
  if (args.validation) {
    const auto messages = (*backend)->debugMessages();
    for (const auto& m : messages) std::cerr << "postfx-demo: validation: " << m << "\n";
    if (!messages.empty()) return 1;
  }
  return 0;
}

}  // namespace postfx::demo
