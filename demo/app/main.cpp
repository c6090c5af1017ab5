// postfx-demo: a glTF scene renderer that hosts postfx on GL or Vulkan,
// rendering only the scene buffers the chain asks for.
#include <iostream>

#include "app/demo_args.hpp"
#include "app/demo_runs.hpp"

int main(int argc, char** argv) {
  using namespace postfx::demo;
  auto args = parseDemoArgs(argc, argv);
  if (!args) {
    std::cerr << "postfx-demo: " << args.error().describe() << "\n" << demoUsage();
    return 2;
  }
  if (args->help) {
    std::cout << demoUsage();
    return 0;
  }
  return args->headless ? runHeadless(*args) : runWindowed(*args);
}
