// hvi convert's keyword reader and deck writer on any text (docs/convert.md). An input that names
// an *INCLUDE is skipped: the fuzzer would read whatever file it names (/dev/zero never ends).
#include <algorithm>
#include <cctype>
#include <cstddef>
#include <cstdint>
#include <string>

#include "hvi/convert/convert_command.hpp"
#include "hvi/convert/keyword_file.hpp"
#include "hvi/core/error.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  std::string text(reinterpret_cast<const char*>(data), size);
  std::string upper = text;
  std::transform(upper.begin(), upper.end(), upper.begin(), [](unsigned char c) { return std::toupper(c); });
  if (upper.find("*INCLUDE") != std::string::npos) return 0;
  try {
    const auto keywords = hvi::convert::parse_keyword_text(text, "model.k");
    hvi::convert::convert_keywords(keywords, "model.k", "model", "mm-ms-kg");
  } catch (const hvi::InputError&) {
  }
  return 0;
}
