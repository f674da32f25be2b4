#include "syntax_error.hpp"

#include <cctype>
#include <cstring>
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

TextPosition first_bare_non_ascii(const std::string& text) {
  enum class State { Bare, Comment, Basic, Literal, MultiBasic, MultiLiteral } state = State::Bare;
  int line = 1, column = 0;
  const auto at = [&](std::size_t i, const char* token) { return text.compare(i, std::strlen(token), token) == 0; };
  for (std::size_t i = 0; i < text.size(); ++i) {
    const auto byte = static_cast<unsigned char>(text[i]);
    if ((byte & 0xC0) != 0x80) ++column;  // a code point starts here
    if (byte == '\n') {
      ++line;
      column = 0;
      if (state == State::Comment || state == State::Basic || state == State::Literal) state = State::Bare;
      continue;
    }
    // Opening and closing triple quotes move three bytes on.
    const auto skip_triple = [&](State next) {
      state = next;
      i += 2;
      column += 2;
    };
    switch (state) {
      case State::Bare:
        if (byte >= 0x80) {
          std::size_t end = i + 1;
          while (end < text.size() && (static_cast<unsigned char>(text[end]) & 0xC0) == 0x80) ++end;
          return {line, column, text.substr(i, end - i)};
        }
        if (byte == '#') {
          state = State::Comment;
        } else if (at(i, "\"\"\"")) {
          skip_triple(State::MultiBasic);
        } else if (at(i, "'''")) {
          skip_triple(State::MultiLiteral);
        } else if (byte == '"') {
          state = State::Basic;
        } else if (byte == '\'') {
          state = State::Literal;
        }
        break;
      case State::Comment:
        break;
      case State::Basic:
      case State::MultiBasic:
        if (byte == '\\' && i + 1 < text.size() && text[i + 1] != '\n') {
          ++i;  // the escaped character cannot end the string
          if ((static_cast<unsigned char>(text[i]) & 0xC0) != 0x80) ++column;
        } else if (state == State::Basic && byte == '"') {
          state = State::Bare;
        } else if (state == State::MultiBasic && at(i, "\"\"\"")) {
          skip_triple(State::Bare);
        }
        break;
      case State::Literal:
        if (byte == '\'') state = State::Bare;
        break;
      case State::MultiLiteral:
        if (at(i, "'''")) skip_triple(State::Bare);
        break;
    }
  }
  return {};
}

}  // namespace hvi::deck::detail
