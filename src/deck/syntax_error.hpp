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

}  // namespace hvi::deck::detail
