// postfx: apply effect chains to image files, list the effects.
#include <algorithm>
#include <filesystem>
#include <iostream>

#include "cli_args.hpp"
#include "postfx/chain.hpp"
#include "postfx/null_device.hpp"
#include "postfx/support/headless.hpp"
#include "postfx/support/image_io.hpp"

using namespace postfx;

namespace {

int fail(const Error& e) {
  std::cerr << "postfx: " << e.describe() << "\n";
  return 1;
}

int list(Registry& registry) {
  for (const EffectSummary& e : registry.available()) {
    if (!e.problem.empty()) {
      std::cout << e.name << " [" << e.origin << "] not loadable: " << e.problem << "\n";
      continue;
    }
    std::cout << e.name << " — " << e.description << (e.origin == "built-in" ? "" : " [" + e.origin + "]") << "\n";
    for (const ParamDesc& p : e.params) {
      std::cout << "    " << p.name << " : " << toString(p.type) << " = "
                << toString(toValue(p, p.defaultValue));
      if (p.type == ParamType::File) {
        std::cout << "  (a path; \"\": the built-in table)";
      } else if (p.type == ParamType::Enum) {
        std::cout << "  {";
        for (size_t i = 0; i < p.choices.size(); ++i) std::cout << (i ? "|" : "") << p.choices[i];
        std::cout << "}";
      } else if (p.type != ParamType::Bool) {
        // Per-component ranges: the first component's, noted when they differ.
        bool uniform = true;
        for (int i = 1; i < componentCount(p.type); ++i)
          uniform = uniform && p.min[i] == p.min[0] && p.max[i] == p.max[0];
        std::cout << "  [" << p.min[0] << ", " << p.max[0] << "]" << (uniform ? "" : " (component 0)");
      }
      if (!p.description.empty()) std::cout << "  " << p.description;
      std::cout << "\n";
    }
  }
  return 0;
}

int plan(const cli::Args& args, Registry& registry) {
  auto format = parseFormat(args.inputFormat);
  if (!format) return fail(makeError(ErrorCode::InvalidArgument, "--input-format '" + args.inputFormat + "' is not a format"));
  // Planning needs no GPU: the chain runs on a device that validates and renders nothing.
  NullDevice device;
  ChainOptions options;
  options.fuse = args.fuse;
  options.cull = args.cull;
  options.naive = args.naive;
  Chain chain(device, registry, options);
  if (auto s = support::insertEffectSpecs(chain, registry, args.effects); !s) return fail(s.error());
  auto p = chain.plan({args.width, args.height, *format});
  if (!p) return fail(p.error());
  std::cout << p->describe();
  return 0;
}

int apply(const cli::Args& args, Registry& registry) {
  std::optional<Format> outFormat;
  if (!args.outputFormat.empty()) {
    outFormat = parseFormat(args.outputFormat);
    if (!outFormat)
      return fail(makeError(ErrorCode::InvalidArgument, "--format '" + args.outputFormat + "': expected rgba8, rgba8_srgb, rgba16f or rgba32f"));
  }
  if (std::filesystem::path(args.output).extension() != ".png")
    return fail(makeError(ErrorCode::WrongExtension, "'" + args.output + "': output images are written as .png"));
  // OUT must not be IN under any spelling (a symlink, "./", another path to
  // the same file): the output would replace the only copy of the input.
  std::error_code ec;
  if (std::filesystem::exists(args.output, ec) && std::filesystem::equivalent(args.input, args.output, ec)) {
    std::cerr << "postfx: OUT '" << args.output << "' is the input file '" << args.input
              << "'; refusing to overwrite the input\n";
    return 2;
  }
  auto image = support::loadImage(args.input);
  if (!image) return fail(image.error());
  auto opened = headless::create(args.backend);  // "vulkan" or "gl" (ShaderPath::Auto)
  if (!opened) return fail(opened.error());
  Device& device = (*opened)->device();
  ChainOptions options;
  options.outputFormat = outFormat;
  options.fuse = args.fuse;
  Chain chain(device, registry, options);
  if (auto s = support::insertEffectSpecs(chain, registry, args.effects); !s) return fail(s.error());
  auto input = device.createTexture({image->width, image->height, image->format});
  if (!input) return fail(input.error());
  if (auto s = device.upload(*input, image->bytes); !s) return fail(s.error());
  auto output = chain.apply({*input, 0.0, 0.0});
  if (!output) return fail(output.error());
  auto desc = device.describe(*output);
  if (!desc) return fail(desc.error());
  Image result(desc->width, desc->height, desc->format);
  if (auto s = device.download(*output, result.bytes); !s) return fail(s.error());
  device.destroyTexture(*input);
  if (auto s = support::savePng(args.output, result); !s) return fail(s.error());
  std::cout << "postfx: " << args.input << " → " << args.output << " (" << args.backend << ", "
            << chain.size() << " effect" << (chain.size() == 1 ? "" : "s") << ")\n";
  for (const IterationReport& r : chain.lastIterations()) {
    std::cout << "postfx: " << r.pass << ": " << r.iterations << " run(s) of at most " << r.bound << ", ";
    if (r.checkEvery == 0) std::cout << "never checked (fixed count)\n";
    else if (r.converged) std::cout << "converged (checked every " << r.checkEvery << ")\n";
    else std::cout << "bound reached, " << r.changedLast << " pixel(s) still changing\n";
  }
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  auto args = cli::parseArgs(argc, argv);
  if (!args) {
    std::cerr << "postfx: " << args.error().message << "\n" << cli::usage();
    return 2;
  }
  if (args->command == "help") {
    std::cout << cli::usage();
    return 0;
  }
  Registry registry = Registry::withBuiltins();
  for (const auto& dir : args->searchPaths) registry.addSearchPath(dir);
  if (args->command == "list") return list(registry);
  if (args->command == "plan") return plan(*args, registry);
  return apply(*args, registry);
}
