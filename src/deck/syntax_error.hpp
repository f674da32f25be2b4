#pragma once
// What a TOML syntax error says beyond the parser's description: the offending source line with a
// caret under the column, as compilers print it, and the key the line defines when there is one.
#include <string>

namespace hvi::deck::detail {

struct SyntaxContext {
  std::string key;      // dotted path from the enclosing [table] header ("run.end_time"); may be empty
  std::string excerpt;  // "  <line>\n  <spaces>^" (tabs kept, so the caret lines up); empty past the text
};

// `line` and `column` count from 1, as toml++ reports them.
SyntaxContext syntax_context(const std::string& text, int line, int column);

// Where the first character beyond ASCII outside a string or comment is (TOML allows none there),
// or line 0. parse_toml refuses such text itself: toml++ 3.3 (Debian 12) reaches
// __builtin_unreachable on U+00A1-U+0499 there (found by tests/fuzz), undefined behaviour.
struct TextPosition {
  int line = 0, column = 0;
  std::string character;  // its UTF-8 bytes
};
TextPosition first_bare_non_ascii(const std::string& text);

}  // namespace hvi::deck::detail
