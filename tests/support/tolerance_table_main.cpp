// Prints docs/testing.md's tolerance table rendered from
// tests/support/tolerances.cpp; with --write FILE, replaces the table between
// the markers in FILE (tools/tolerance_table.sh runs it on docs/testing.md).
#include <fstream>
#include <iostream>
#include <sstream>
#include <string>

#include "support/tolerances.hpp"

int main(int argc, char** argv) {
  using namespace postfx::testing::tolerance;
  const std::string table = toleranceTableMarkdown();
  if (argc == 1) {
    std::cout << table;
    return 0;
  }
  if (argc != 3 || std::string(argv[1]) != "--write") {
    std::cerr << "usage: " << argv[0] << " [--write FILE]\n";
    return 2;
  }
  const std::string path = argv[2];
  std::ifstream in(path, std::ios::binary);
  if (!in) {
    std::cerr << path << ": cannot read\n";
    return 1;
  }
  std::ostringstream s;
  s << in.rdbuf();
  std::string error;
  const std::string updated = withTableBlock(s.str(), table, error);
  if (!error.empty()) {
    std::cerr << path << ": " << error << "\n";
    return 1;
  }
  if (updated == s.str()) {
    std::cout << path << ": tolerance table already up to date\n";
    return 0;
  }
  std::ofstream out(path, std::ios::binary | std::ios::trunc);
  out << updated;
  if (!out) {
    std::cerr << path << ": cannot write\n";
    return 1;
  }
  std::cout << path << ": tolerance table rewritten\n";
  return 0;
}
