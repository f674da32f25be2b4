#pragma once
// The fields of a keyword's data cards, by the names of the LS-DYNA manual (docs/convert.md). A
// card is fixed-width (most keywords: 8 fields of 10 columns) or comma-separated free format; a
// blank or missing field takes its default, a missing optional card all its defaults. Values come
// back in SI units: each field has a dimension, and Units says what the file's units are.
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hvi/convert/keyword_file.hpp"

namespace hvi::convert {

// The file's units as powers of ten of metres, seconds and kilograms (LS-DYNA takes any consistent
// set; the usual ones are decimal): mm-ms-kg is {-3, -3, 0}.
struct Units {
  int length = 0, time = 0, mass = 0;
};

// What a field measures; its power of ten to SI follows from Units.
enum class Dim { None, Length, Time, Mass, Velocity, Density, Stress, Rate, SpecificHeat };
int si_exponent(Dim dim, const Units& units);
double si_factor(Dim dim, const Units& units);

// The number a field's text gives times 10^exponent, scaled in the decimal text before it is read
// (one rounding, as if the file had been written in SI); nullopt when the text is not a number.
std::optional<double> scaled_number(std::string_view text, int exponent);

struct Field {
  std::string name;
  Dim dim = Dim::None;
};

class CardFields {
 public:
  // Card `index` of `keyword` (absent: every field blank), cut at `widths` (the last repeats).
  CardFields(const Keyword& keyword, std::size_t index, std::vector<Field> fields, const Units& units,
             std::vector<int> widths = {10});

  bool given(const std::string& name) const;
  double number(const std::string& name, double fallback = 0.0) const;  // SI
  std::int64_t integer(const std::string& name, std::int64_t fallback = 0) const;
  std::string text(const std::string& name) const;  // trimmed, as written

  // InputError at the field: "file:line:column: error: *KEYWORD FIELD: message".
  [[noreturn]] void fail(const std::string& name, const std::string& message) const;
  // The whole card's location (the keyword's when the card is missing).
  const SourceLocation& where() const { return where_; }

 private:
  std::size_t index_of(const std::string& name) const;

  std::string keyword_;
  std::vector<Field> fields_;
  std::vector<std::string> values_;
  std::vector<int> columns_;  // 1-based start column of each field (0: free format)
  SourceLocation where_;
  Units units_;
};

// Every data card of a keyword after `first`, read as a list of integers (set members, ...).
std::vector<std::int64_t> integer_list(const Keyword& keyword, std::size_t first, int width);

}  // namespace hvi::convert
