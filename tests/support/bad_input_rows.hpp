// docs/testing.md's one table of bad inputs, generated from the tests. Each
// test that owns a kind of bad input (the CLI's arguments and files, image
// files, effect files and parameter values, glTF files) checks its cases and
// writes their rows to POSTFX_BAD_INPUTS_DIR/<source>.md; the ctest
// docs.bad_inputs_table (tests/support/bad_inputs_table.cmake) joins them in a
// fixed order and fails when the doc's table differs from them
// (POSTFX_WRITE_DOCS=1 rewrites the doc instead).
#pragma once

#include <filesystem>
#include <fstream>
#include <string>
#include <vector>

namespace postfx::testing {

struct BadInputRow {
  std::string kind;      // "CLI", "image file", "effect file", "parameter", "glTF file"
  std::string what;      // the case
  std::string expected;  // the error code or exit status asked for
  std::string message;   // what postfx said (first line), folders abbreviated
};

// `s` with every `from` replaced by `to`.
inline std::string replaceAll(std::string s, const std::string& from, const std::string& to) {
  if (from.empty()) return s;
  for (size_t at = 0; (at = s.find(from, at)) != std::string::npos; at += to.size()) s.replace(at, from.size(), to);
  return s;
}

// A message as one table cell: one line, no '|' or '`' breaking the cell, at most 300 characters.
inline std::string messageCell(std::string m) {
  m = replaceAll(replaceAll(replaceAll(std::move(m), "\n", " "), "|", "\\|"), "`", "'");
  if (m.size() > 300) m = m.substr(0, 297) + "...";
  return "`" + m + "`";
}

// Writes `rows` as markdown table rows (no header) to POSTFX_BAD_INPUTS_DIR/<source>.md.
inline bool writeBadInputRows(const std::string& source, const std::vector<BadInputRow>& rows) {
  const std::filesystem::path dir = POSTFX_BAD_INPUTS_DIR;
  std::filesystem::create_directories(dir);
  std::ofstream out(dir / (source + ".md"), std::ios::binary | std::ios::trunc);
  for (const BadInputRow& r : rows)
    out << "| " << r.kind << " | " << r.what << " | " << r.expected << " | " << messageCell(r.message) << " |\n";
  return bool(out);
}

}  // namespace postfx::testing
