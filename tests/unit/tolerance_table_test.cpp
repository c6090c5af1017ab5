// docs/testing.md's tolerance table is what tests/support/tolerances.cpp
// renders from the constants the tests assert: a bound changed on one side
// only fails here, with the differing rows and the command that regenerates
// the document.
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "support/tolerances.hpp"

namespace postfx::testing::tolerance {
namespace {

std::string readFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

TEST(ToleranceTable, DocumentMatchesTheConstants) {
  const std::string doc = readFile(POSTFX_TESTING_DOC);
  ASSERT_FALSE(doc.empty()) << POSTFX_TESTING_DOC << " is missing or empty";
  std::string error;
  const std::string documented = tableBlockOf(doc, error);
  ASSERT_TRUE(error.empty()) << POSTFX_TESTING_DOC << ": " << error;
  const std::string generated = toleranceTableMarkdown();
  EXPECT_TRUE(documented == generated) << POSTFX_TESTING_DOC << "'s tolerance table disagrees with "
                                   << "tests/support/tolerances.cpp:\n"
                                   << lineDiff(documented, generated)
                                   << "regenerate it with: bash tools/tolerance_table.sh";
}

std::string collapseWhitespace(const std::string& s) {
  std::string out;
  for (char c : s) {
    const bool space = c == ' ' || c == '\n' || c == '\t';
    if (space && (out.empty() || out.back() == ' ')) continue;
    out += space ? ' ' : c;
  }
  return out;
}

// The README's summary of the bounds is the one the constants render.
TEST(ToleranceTable, ReadmeSummaryMatchesTheConstants) {
  const std::string readme = readFile(POSTFX_README);
  ASSERT_FALSE(readme.empty()) << POSTFX_README << " is missing or empty";
  EXPECT_NE(collapseWhitespace(readme).find(readmeSummary()), std::string::npos)
      << POSTFX_README << " should contain (wrapped as you like):\n" << readmeSummary();
}

// Every row names a target, a bound and a reason; the numbers in a bound come
// from the constants (a changed constant changes the rendered row).
TEST(ToleranceTable, RowsAreCompleteAndFollowTheConstants) {
  for (const Row& r : toleranceRows()) {
    EXPECT_FALSE(r.target.empty());
    EXPECT_FALSE(r.bound.empty()) << r.target;
    EXPECT_FALSE(r.why.empty()) << r.target;
    EXPECT_EQ(r.target.find('\n'), std::string::npos) << r.target;
  }
  EXPECT_NE(toleranceTableMarkdown().find("| RGBA32F | 2e-5 × max(1, \\|e\\|) per value"), std::string::npos)
      << toleranceTableMarkdown();
}

TEST(ToleranceTable, MissingMarkersAreNamed) {
  std::string error;
  EXPECT_TRUE(tableBlockOf("no table here", error).empty());
  EXPECT_NE(error.find("tolerances:begin"), std::string::npos) << error;
  error.clear();
  EXPECT_TRUE(withTableBlock(std::string(kTableBegin) + "\n| a |\n", "x", error).empty());
  EXPECT_NE(error.find("tolerances:end"), std::string::npos) << error;
  error.clear();
  const std::string doc = std::string("intro\n") + kTableBegin + "\nold\n" + kTableEnd + "\nafter\n";
  EXPECT_EQ(withTableBlock(doc, "new\n", error), std::string("intro\n") + kTableBegin + "\nnew\n" + kTableEnd + "\nafter\n");
  EXPECT_TRUE(error.empty());
}

}  // namespace
}  // namespace postfx::testing::tolerance
