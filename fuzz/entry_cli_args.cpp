#include <string>
#include <vector>

#include "cli_args.hpp"
#include "fuzz_entries.hpp"

namespace postfx::fuzz {

void cliArgsEntry(const uint8_t* data, size_t size) {
  std::vector<std::string> args = {"postfx"};
  std::string current;
  for (size_t i = 0; i < size && args.size() < 64; ++i) {
    if (data[i] == 0) {
      args.push_back(current);
      current.clear();
    } else {
      current.push_back(char(data[i]));
    }
  }
  if (args.size() < 64) args.push_back(current);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  auto parsed = cli::parseArgs(int(args.size()), argv.data());
  (void)parsed;
}

}  // namespace postfx::fuzz
