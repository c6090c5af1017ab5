// The .cube LUT parser (Adobe Cube LUT 1.0 plus Resolve's input ranges); the
// accepted grammar and every refusal are listed in color_lut.hpp.
#include <charconv>
#include <cfloat>
#include <cmath>
#include <optional>
#include <sstream>

#include "postfx/color_lut.hpp"

namespace postfx {
namespace {

struct Token {
  std::string_view text;
  int column = 0;  // 1-based
};

bool isSpace(char c) { return c == ' ' || c == '\t' || c == '\r' || c == '\f' || c == '\v'; }

// Whitespace-separated tokens of `line` up to a '#'.
std::vector<Token> tokenize(std::string_view line) {
  std::vector<Token> out;
  size_t i = 0;
  while (i < line.size()) {
    while (i < line.size() && isSpace(line[i])) ++i;
    if (i >= line.size() || line[i] == '#') break;
    const size_t start = i;
    while (i < line.size() && !isSpace(line[i]) && line[i] != '#') ++i;
    out.push_back({line.substr(start, i - start), int(start) + 1});
  }
  return out;
}

class CubeParser {
 public:
  explicit CubeParser(const std::string& path) : path_(path) { lut_.size = 0, lut_.dimensions = 0; }

  Error error(int line, int column, const std::string& message) const {
    return makeError(ErrorCode::ParseError, message, {path_, line, column});
  }

  Result<ColorLut> parse(std::string_view text) {
    if (text.size() > kMaxLutFileBytes)
      return error(0, 0, "LUT file of " + std::to_string(text.size()) + " bytes (at most " +
                             std::to_string(kMaxLutFileBytes) + ")");
    if (text.substr(0, 3) == "\xEF\xBB\xBF") text.remove_prefix(3);
    int line = 0;
    for (size_t at = 0; at < text.size();) {
      const size_t end = std::min(text.find('\n', at), text.size());
      ++line;
      raw_ = text.substr(at, end - at);
      if (!raw_.empty() && raw_.back() == '\r') raw_.remove_suffix(1);
      if (Status s = parseLine(line); !s) return s.error();
      at = end + 1;
    }
    return finish(std::max(line, 1));
  }

 private:
  static bool known(std::string_view k) {
    for (const char* name : {"TITLE", "LUT_3D_SIZE", "LUT_1D_SIZE", "DOMAIN_MIN", "DOMAIN_MAX", "LUT_1D_INPUT_RANGE",
                             "LUT_3D_INPUT_RANGE"})
      if (k == name) return true;
    return false;
  }

  // A word that is no number ("nan" and "inf" are numbers: refused as data).
  static bool word(std::string_view k) {
    const char c = k[0];
    double v = 0;
    const auto r = std::from_chars(k.data(), k.data() + k.size(), v);
    const bool number = r.ec != std::errc::invalid_argument && r.ptr == k.data() + k.size();
    return !number && ((c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_');
  }

  Status parseLine(int line) {
    std::vector<Token> tokens = tokenize(raw_);
    if (tokens.empty()) return okStatus();
    const std::string_view k = tokens[0].text;
    // Past the data only known keywords are keywords; anything else is data.
    if (!known(k) && (entries_ > 0 || !word(k))) return dataLine(tokens, line);
    if (entries_ > 0)
      return error(line, tokens[0].column, "keyword '" + std::string(k) + "' after the table data (keywords come first)");
    if (k == "TITLE") return title(raw_, tokens, line);
    if (k == "LUT_3D_SIZE" || k == "LUT_1D_SIZE") return size(tokens, line, k == "LUT_3D_SIZE" ? 3 : 1);
    if (k == "DOMAIN_MIN" || k == "DOMAIN_MAX") return domain(tokens, line, k == "DOMAIN_MAX");
    if (k == "LUT_1D_INPUT_RANGE" || k == "LUT_3D_INPUT_RANGE") return inputRange(tokens, line);
    return error(line, tokens[0].column,
                 "unknown keyword '" + std::string(k) +
                     "' (TITLE, LUT_3D_SIZE, LUT_1D_SIZE, DOMAIN_MIN, DOMAIN_MAX, LUT_1D_INPUT_RANGE, LUT_3D_INPUT_RANGE)");
  }

  Status once(const Token& keyword, int line, int& seenAt) {
    if (seenAt)
      return error(line, keyword.column,
                   "'" + std::string(keyword.text) + "' given twice (first on line " + std::to_string(seenAt) + ")");
    seenAt = line;
    return okStatus();
  }

  Status arity(const std::vector<Token>& tokens, int line, size_t n) {
    if (tokens.size() == n + 1) return okStatus();
    const std::string what = "'" + std::string(tokens[0].text) + "' takes " + std::to_string(n) +
                             (n == 1 ? " value" : " values") + ", " + std::to_string(tokens.size() - 1) + " given";
    return error(line, tokens.size() > n + 1 ? tokens[n + 1].column : int(raw_.size()) + 1, what);
  }

  Result<double> number(const Token& t, int line) const {
    std::string_view s = t.text;
    if (s.size() > 1 && s[0] == '+' && s[1] != '-') s.remove_prefix(1);
    double v = 0;
    const auto r = std::from_chars(s.data(), s.data() + s.size(), v);
    if (r.ec == std::errc::result_out_of_range)
      return error(line, t.column, "'" + std::string(t.text) + "' is not a finite number");
    if (r.ec != std::errc() || r.ptr != s.data() + s.size())
      return error(line, t.column, "'" + std::string(t.text) + "' is not a number");
    if (!std::isfinite(v)) return error(line, t.column, "'" + std::string(t.text) + "' is not a finite number");
    if (std::fabs(v) > double(FLT_MAX)) return error(line, t.column, "'" + std::string(t.text) + "' is outside the fp32 range");
    return v;
  }

  Status title(std::string_view raw, const std::vector<Token>& tokens, int line) {
    POSTFX_TRY(once(tokens[0], line, titleAt_));
    const size_t open = raw.find('"', size_t(tokens[0].column - 1) + 5);
    const size_t close = open == std::string_view::npos ? open : raw.find('"', open + 1);
    if (open == std::string_view::npos || close == std::string_view::npos)
      return error(line, open == std::string_view::npos ? int(raw.size()) + 1 : int(open) + 1,
                   "TITLE takes a quoted string (TITLE \"name\")");
    const std::vector<Token> rest = tokenize(raw.substr(close + 1));
    if (!rest.empty())
      return error(line, int(close + 1) + rest[0].column, "unexpected text after the TITLE's closing quote");
    lut_.title = std::string(raw.substr(open + 1, close - open - 1));
    return okStatus();
  }

  Status size(const std::vector<Token>& tokens, int line, uint32_t dims) {
    int& seen = dims == 3 ? size3At_ : size1At_;
    POSTFX_TRY(once(tokens[0], line, seen));
    const int other = dims == 3 ? size1At_ : size3At_;
    if (other)
      return error(line, tokens[0].column,
                   std::string("both LUT_1D_SIZE and LUT_3D_SIZE (the other on line ") + std::to_string(other) +
                       "): a file holds one table");
    POSTFX_TRY(arity(tokens, line, 1));
    const Token& t = tokens[1];
    const uint32_t hi = dims == 3 ? kMaxLut3DSize : kMaxLut1DSize;
    int64_t n = 0;
    const auto r = std::from_chars(t.text.data(), t.text.data() + t.text.size(), n);
    if (r.ec != std::errc() || r.ptr != t.text.data() + t.text.size())
      return error(line, t.column, std::string(tokens[0].text) + " takes an integer, not '" + std::string(t.text) + "'");
    if (n < int64_t(kMinLutSize) || n > int64_t(hi))
      return error(line, t.column, std::string(tokens[0].text) + " " + std::string(t.text) + " is outside [" +
                                       std::to_string(kMinLutSize) + ", " + std::to_string(hi) + "]");
    lut_.dimensions = dims;
    lut_.size = uint32_t(n);
    expected_ = dims == 3 ? size_t(n) * size_t(n) * size_t(n) : size_t(n);
    sizeKeyword_ = std::string(tokens[0].text) + " " + std::to_string(n);
    lut_.rgb.reserve(expected_ * 3);
    return okStatus();
  }

  Status domain(const std::vector<Token>& tokens, int line, bool max) {
    POSTFX_TRY(once(tokens[0], line, max ? maxAt_ : minAt_));
    if (rangeAt_) return error(line, tokens[0].column, "DOMAIN_MIN/DOMAIN_MAX and an INPUT_RANGE both given (the range on line " + std::to_string(rangeAt_) + ")");
    POSTFX_TRY(arity(tokens, line, 3));
    for (size_t c = 0; c < 3; ++c) {
      auto v = number(tokens[c + 1], line);
      if (!v) return v.error();
      (max ? lut_.domainMax : lut_.domainMin)[c] = *v;
      (max ? maxColumn_ : minColumn_)[c] = tokens[c + 1].column;
    }
    return okStatus();
  }

  Status inputRange(const std::vector<Token>& tokens, int line) {
    POSTFX_TRY(once(tokens[0], line, rangeAt_));
    if (minAt_ || maxAt_) return error(line, tokens[0].column, "an INPUT_RANGE and DOMAIN_MIN/DOMAIN_MAX both given (on line " + std::to_string(minAt_ ? minAt_ : maxAt_) + ")");
    POSTFX_TRY(arity(tokens, line, 2));
    for (size_t k = 0; k < 2; ++k) {
      auto v = number(tokens[k + 1], line);
      if (!v) return v.error();
      for (size_t c = 0; c < 3; ++c) {
        (k ? lut_.domainMax : lut_.domainMin)[c] = *v;
        (k ? maxColumn_ : minColumn_)[c] = tokens[k + 1].column;
      }
    }
    minAt_ = maxAt_ = 0;
    return okStatus();
  }

  Status dataLine(const std::vector<Token>& tokens, int line) {
    if (!lut_.size)
      return error(line, tokens[0].column, "table data before LUT_3D_SIZE or LUT_1D_SIZE");
    if (entries_ == 0) POSTFX_TRY(checkDomain());
    if (entries_ == expected_)
      return error(line, tokens[0].column, "more than the " + std::to_string(expected_) + " entries " + sizeKeyword_ + " holds");
    if (tokens.size() != 3)
      return error(line, tokens.size() > 3 ? tokens[3].column : tokens.back().column + int(tokens.back().text.size()),
                   "a table entry is 3 numbers (r g b), this line has " + std::to_string(tokens.size()));
    for (const Token& t : tokens) {
      auto v = number(t, line);
      if (!v) return v.error();
      lut_.rgb.push_back(*v);
    }
    ++entries_;
    lastDataLine_ = line;
    return okStatus();
  }

  // min < max per channel, reported at the keyword given last.
  Status checkDomain() const {
    for (size_t c = 0; c < 3; ++c) {
      // The shader's scale 1 / (max - min) must be a finite fp32.
      if (lut_.domainMin[c] < lut_.domainMax[c] && std::isfinite(float(1.0 / (lut_.domainMax[c] - lut_.domainMin[c])))) continue;
      const bool atMax = maxAt_ >= minAt_ && maxAt_ != 0;
      const int line = rangeAt_ ? rangeAt_ : atMax ? maxAt_ : minAt_;
      const int column = rangeAt_ || atMax ? maxColumn_[c] : minColumn_[c];
      static const char* channel[] = {"red", "green", "blue"};
      std::ostringstream what;
      what << "domain min >= max on " << channel[c] << " (min " << lut_.domainMin[c] << ", max " << lut_.domainMax[c]
           << "; max - min must also be wide enough for 1 / (max - min) to be a finite fp32)";
      return error(line, column, what.str());
    }
    return okStatus();
  }

  Result<ColorLut> finish(int lastLine) {
    if (!lut_.size) return error(lastLine, 0, "no LUT_3D_SIZE or LUT_1D_SIZE in the file");
    if (entries_ == 0) POSTFX_TRY(checkDomain());
    if (entries_ < expected_)
      return error(lastDataLine_ ? lastDataLine_ : lastLine, 0,
                   std::to_string(entries_) + " entries, " + sizeKeyword_ + " needs " + std::to_string(expected_));
    return std::move(lut_);
  }

  const std::string& path_;
  std::string_view raw_;  // the line being parsed
  ColorLut lut_;
  size_t expected_ = 0, entries_ = 0;
  std::string sizeKeyword_;
  int titleAt_ = 0, size3At_ = 0, size1At_ = 0, minAt_ = 0, maxAt_ = 0, rangeAt_ = 0, lastDataLine_ = 0;
  std::array<int, 3> minColumn_{}, maxColumn_{};
};

}  // namespace

Result<ColorLut> parseCubeLut(const std::string& path, std::string_view text) { return CubeParser(path).parse(text); }

}  // namespace postfx
