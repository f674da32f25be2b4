// The deck parser on any text (tests/fuzz/CMakeLists.txt). Include files resolve as for hvi run:
// against the repository's decks/ (the seeds' materials/*.toml), read from disk.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string deck(reinterpret_cast<const char*>(data), size);
  static const hvi::deck::FileReader disk = hvi::deck::local_file_reader();
  const hvi::deck::FileReader read = [&deck](const std::string& path) -> std::optional<std::string> {
    if (path == "fuzz_deck.toml") return deck;
    return disk(path);
  };
  hvi::deck::ParseOptions options;
  options.include_dirs = hvi::deck::default_include_dirs();
  options.output_dir = "out";  // the deck's [output] dir is not touched: parsing writes nothing
  try {
    hvi::deck::parse_deck("fuzz_deck.toml", read, options);
  } catch (const hvi::InputError&) {
    // a clear message: what every bad deck must end in
  }
  return 0;
}
