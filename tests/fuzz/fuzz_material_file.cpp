// The material file parser (`hvi material`, [[material]] include) on any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  const hvi::deck::FileReader read = [&text](const std::string&) -> std::optional<std::string> { return text; };
  try {
    hvi::deck::parse_material_file("material.toml", read);
  } catch (const hvi::InputError&) {
  }
  return 0;
}
