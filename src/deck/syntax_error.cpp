#include "syntax_error.hpp"

#include <cctype>
#include <vector>

namespace hvi::deck::detail {

namespace {

std::vector<std::string> split_lines(const std::string& text) {
  std::vector<std::string> lines(1);
  for (char c : text) {
    if (c == '\n') {
      lines.emplace_back();
    } else if (c != '\r') {
      lines.back() += c;
    }
  }
  return lines;
}

std::string trim(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

// Bare and dotted keys only ("end_time", "shape.radius"): a quoted key is left unnamed rather than
// guessed at.
bool is_bare_key(const std::string& key) {
  if (key.empty()) return false;
  for (char c : key)
    if (!(std::isalnum(static_cast<unsigned char>(c)) || c == '_' || c == '-' || c == '.')) return false;
  return true;
}

// The table a line sits in: the nearest "[name]" or "[[name]]" header above it.
std::string enclosing_table(const std::vector<std::string>& lines, std::size_t index) {
  for (std::size_t i = index; i-- > 0;) {
    std::string header = trim(lines[i]);
    if (header.empty() || header.front() != '[') continue;
    const auto close = header.find(']');
    if (close == std::string::npos) return {};
    std::string name = trim(header.substr(header.starts_with("[[") ? 2 : 1, close - (header.starts_with("[[") ? 2 : 1)));
    return is_bare_key(name) ? name : std::string();
  }
  return {};
}

}  // namespace

SyntaxContext syntax_context(const std::string& text, int line, int column) {
  SyntaxContext context;
  const std::vector<std::string> lines = split_lines(text);
  if (line < 1 || static_cast<std::size_t>(line) > lines.size()) return context;
  const std::string& source = lines[static_cast<std::size_t>(line - 1)];
  // One pad character per code point before the column (columns count code points, not bytes).
  std::string pad;
  int before = 0;
  for (std::size_t i = 0; i < source.size() && before + 1 < column; ++i) {
    if ((static_cast<unsigned char>(source[i]) & 0xC0) == 0x80) continue;  // a continuation byte
    pad += source[i] == '\t' ? '\t' : ' ';
    ++before;
  }
  context.excerpt = "  " + source + "\n  " + pad + "^";
  // "key = value" with the error after the '=': the key is what was being defined.
  const auto equals = source.find('=');
  if (equals != std::string::npos && static_cast<std::size_t>(column) > equals + 1) {
    const std::string key = trim(source.substr(0, equals));
    if (is_bare_key(key)) {
      const std::string table = enclosing_table(lines, static_cast<std::size_t>(line - 1));
      context.key = table.empty() ? key : table + "." + key;
    }
  }
  return context;
}

}  // namespace hvi::deck::detail
