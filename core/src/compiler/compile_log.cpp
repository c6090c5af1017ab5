#include "compiler/compile_log.hpp"

#include <cctype>
#include <regex>
#include <sstream>

namespace postfx {
namespace {

std::string sourceLine(const std::string& text, int line) {
  std::istringstream in(text);
  std::string l;
  for (int i = 1; std::getline(in, l); ++i)
    if (i == line) return l;
  return {};
}

// 1-based column of `token` as a whole word in `line`, or 0.
int findToken(const std::string& line, const std::string& token) {
  if (token.empty()) return 0;
  auto isWord = [](char c) { return std::isalnum(static_cast<unsigned char>(c)) || c == '_'; };
  for (size_t pos = line.find(token); pos != std::string::npos; pos = line.find(token, pos + 1)) {
    const bool startOk = pos == 0 || !isWord(line[pos - 1]) || !isWord(token.front());
    const size_t end = pos + token.size();
    const bool endOk = end >= line.size() || !isWord(line[end]) || !isWord(token.back());
    if (startOk && endOk) return int(pos) + 1;
  }
  return 0;
}

}  // namespace

Error compileLogError(const std::string& log, const ShaderSource& source) {
  static const std::regex errorLine(R"(ERROR: (.*):(\d+): '([^']*)' : ([^\n]*))");
  static const std::regex columnLine(R"(\((\d+)\): error at column (\d+))");
  SourceLocation where{source.path, 0, 0};
  std::string message;
  int errorCount = 0;
  for (auto it = std::sregex_iterator(log.begin(), log.end(), errorLine); it != std::sregex_iterator();
       ++it) {
    if (errorCount++ > 0) continue;
    where.file = (*it)[1];
    where.line = std::stoi((*it)[2]);
    const std::string token = (*it)[3];
    std::string text = (*it)[4];
    while (!text.empty() && std::isspace(static_cast<unsigned char>(text.back()))) text.pop_back();
    message = token.empty() ? text : "'" + token + "' : " + text;
    if (where.file == source.path) where.column = findToken(sourceLine(source.text, where.line), token);
  }
  std::smatch m;
  if (where.column == 0 && std::regex_search(log, m, columnLine) && std::stoi(m[1]) == where.line)
    where.column = std::stoi(m[2]);
  if (errorCount == 0) {
    message = log.substr(0, log.find('\n'));
    if (message.empty()) message = "compilation failed";
  } else if (errorCount > 1) {
    message += " (and " + std::to_string(errorCount - 1) + " more)";
  }
  return makeError(ErrorCode::CompileError, message, where);
}

}  // namespace postfx
