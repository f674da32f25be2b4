#pragma once
// Characters beyond ASCII and toml++ 3.3.0, the version Debian 12 ships. Its parser asks whether a
// character is whitespace through a generated classifier whose `switch` ends in
// `__builtin_unreachable` for U+00A1-U+0499 and other code points below U+FEFF: undefined behaviour
// (tests/fuzz found it, docs/reliability.md "Fuzzing"). It asks outside strings, where TOML allows
// no such character, and inside multi-line basic strings after a backslash, where a line-ending
// backslash may be followed by any text. parse_toml therefore
//   1. refuses text that is not UTF-8 and characters beyond ASCII outside strings and comments,
//   2. hands toml++ the text with every code point U+0080-U+FFFF moved to plane 16
//      (U+100080-U+10FFFF), which the classifier rejects before its `switch`; one code point for
//      one, so toml++'s lines and columns are those of the deck,
//   3. moves the keys and strings of the parsed table back.
// A deck's own plane-16 characters (private use) would be ambiguous and are refused in step 1.
#include <toml++/toml.h>

#include <string>
#include <string_view>

namespace hvi::deck::detail {

// A place in a text, lines and columns from 1, columns in code points as toml++ counts them.
struct TextPosition {
  int line = 0, column = 0;
  std::string character;  // the UTF-8 bytes there (one byte if they are not UTF-8)
};

// The first byte that does not start or continue a well-formed UTF-8 sequence (overlong forms,
// surrogates and code points past U+10FFFF included), or line 0.
TextPosition first_invalid_utf8(const std::string& text);

// The first plane-16 code point (U+100000-U+10FFFF), or line 0.
TextPosition first_plane16(const std::string& text);

// Where the first character beyond ASCII outside a string or comment is, or line 0.
TextPosition first_bare_non_ascii(const std::string& text);

// Step 2 on valid UTF-8 without plane-16 code points.
std::string shift_to_plane16(const std::string& text);

// Step 3: plane-16 code points back to U+0080-U+FFFF, in a string or in every key and string of a
// table.
std::string shift_from_plane16(std::string_view text);
void shift_from_plane16(toml::table& table);

}  // namespace hvi::deck::detail
