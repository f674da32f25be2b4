#pragma once
// LS-DYNA keyword files as keywords and their cards (docs/convert.md): the reader behind
// `hvi convert`. It knows the file structure, not what a keyword means: '$' comment lines, a
// keyword line '*NAME' followed by its data cards, '*INCLUDE' (the named file, relative to the
// including file's folder, read in place), '*END' (the rest of the file is ignored). The long and
// I10 formats (*KEYWORD LONG=Y / I10=Y, '+' or '%' after a keyword) are errors at their line.
#include <string>
#include <vector>

#include "hvi/core/error.hpp"

namespace hvi::convert {

struct Card {
  std::string text;  // the line without its line break
  SourceLocation where;
};

struct Keyword {
  std::string name;  // upper case, as written: "*MAT_JOHNSON_COOK_TITLE"
  SourceLocation where;
  std::vector<Card> cards;
};

// The keywords of `path` and of the files it includes, in reading order. InputError at the file and
// line for an unreadable or circular include, a data card before the first keyword, or a format
// hvi does not read.
std::vector<Keyword> read_keyword_file(const std::string& path);

// The same for text already in memory; `file` names it in messages and is the folder includes are
// resolved against.
std::vector<Keyword> parse_keyword_text(const std::string& text, const std::string& file);

}  // namespace hvi::convert
