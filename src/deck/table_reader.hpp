#pragma once
// Typed, located access to one TOML table of a deck. Every accessor checks the type and range of
// what it returns and throws hvi::InputError at the offending key or value, so a section parser
// reads as a list of its keys and their rules.
#include <toml++/toml.h>

#include <array>
#include <cstdint>
#include <limits>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/deck/model.hpp"

namespace hvi::deck::detail {

// Parses TOML text; a syntax error becomes an InputError at the error's line and column in `file`.
toml::table parse_toml(const std::string& text, const std::string& file);

SourceLocation location_in(const std::string& file, const toml::source_region& region);

// Allowed values of a number, worded for messages ("must be > 0", "must be in (0, 1]").
struct Range {
  double lo = -std::numeric_limits<double>::infinity();
  double hi = std::numeric_limits<double>::infinity();
  bool lo_open = false;
  bool hi_open = false;

  static Range above(double lo) { return {lo, std::numeric_limits<double>::infinity(), true, false}; }
  static Range at_least(double lo) { return {lo, std::numeric_limits<double>::infinity(), false, false}; }
  static Range closed(double lo, double hi) { return {lo, hi, false, false}; }
  static Range left_open(double lo, double hi) { return {lo, hi, true, false}; }   // (lo, hi]
  static Range right_open(double lo, double hi) { return {lo, hi, false, true}; }  // [lo, hi)

  bool contains(double x) const;
  std::string describe() const;
};

// One allowed value of a string choice. No value: the name is valid in docs/deck.md but not implemented
// in this version, which is its own error (not "unknown value").
template <class E>
struct Option {
  std::string_view name;
  std::optional<E> value;
};

std::string format_number(double x);

// Converts one value (a table entry or an array element) to a finite number; `key` names it in errors.
double number_value(const toml::node& node, const std::string& file, const std::string& key);

class TableReader {
 public:
  // `file` holds `table`; `what` names the table in messages ("[[body]] 'bar'"); `prefix` starts
  // the dotted key path of its entries ("body" -> "body.spacing"; empty at the top level).
  TableReader(const toml::table& table, std::string file, std::string what, std::string prefix);

  const std::string& file() const { return file_; }
  const std::string& what() const { return what_; }
  std::string path(std::string_view key) const;  // "body.spacing"; an empty key names the table itself

  // Throws at the first key (in file order) that is not in `known`, with a did-you-mean hint.
  // Section parsers call it before reading, so a misspelt required key is reported as the typo
  // it is rather than as a missing key.
  void reject_unknown_keys(const std::vector<std::string_view>& known) const;
  bool has(std::string_view key) const;

  double number(std::string_view key, Range range = {}) const;
  std::optional<double> optional_number(std::string_view key, Range range = {}) const;
  std::int64_t integer(std::string_view key, Range range = {}) const;
  std::optional<std::int64_t> optional_integer(std::string_view key, Range range = {}) const;
  std::string string(std::string_view key) const;
  std::optional<std::string> optional_string(std::string_view key) const;
  std::optional<bool> optional_bool(std::string_view key) const;

  template <std::size_t N>
  std::optional<std::array<double, N>> optional_numbers(std::string_view key) const;
  Vec3 vec3(std::string_view key) const;
  std::optional<Vec3> optional_vec3(std::string_view key) const;
  // A nonzero vector, normalised to unit length.
  std::optional<Vec3> optional_direction(std::string_view key) const;
  Vec3 direction(std::string_view key) const;

  template <class E>
  E choice(std::string_view key, const std::vector<Option<E>>& options) const;
  template <class E>
  std::optional<E> optional_choice(std::string_view key, const std::vector<Option<E>>& options) const;

  // An array of distinct strings, each one of `allowed`.
  std::optional<std::vector<std::string>> optional_name_list(
      std::string_view key, const std::vector<std::string_view>& allowed) const;
  std::vector<std::string> name_list(std::string_view key,
                                     const std::vector<std::string_view>& allowed) const;

  const toml::array& array(std::string_view key) const;

  // Sub-tables (a [header] table or an inline { } table); their entries' key path starts with `key`.
  TableReader table(std::string_view key) const;
  std::optional<TableReader> optional_table(std::string_view key) const;
  // The entries of [[key]]; each is described as "[[key]] 'name'" (or "[[key]] #n" without a name).
  std::vector<TableReader> array_of_tables(std::string_view key) const;

  SourceLocation location() const;
  SourceLocation location_of(std::string_view key) const;
  SourceLocation location_of(const toml::node& node) const;
  // Throws at the value of `key` / at this table (for what the table lacks).
  [[noreturn]] void fail(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_here(std::string_view key, const std::string& message) const;
  [[noreturn]] void fail_missing(std::string_view key) const;

 private:
  const toml::node& node(std::string_view key) const;  // the value of a key that is present
  std::size_t choice_index(std::string_view key, const std::vector<std::string_view>& names) const;
  std::vector<double> numbers(std::string_view key, std::size_t count) const;

  const toml::table* table_;
  std::string file_;
  std::string what_;
  std::string prefix_;
};

// ---------------------------------------------------------------- templates

template <std::size_t N>
std::optional<std::array<double, N>> TableReader::optional_numbers(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const std::vector<double> values = numbers(key, N);
  std::array<double, N> out{};
  for (std::size_t i = 0; i < N; ++i) out[i] = values[i];
  return out;
}

template <class E>
std::optional<E> TableReader::optional_choice(std::string_view key,
                                              const std::vector<Option<E>>& options) const {
  if (!has(key)) return std::nullopt;
  std::vector<std::string_view> names;
  for (const Option<E>& option : options) names.push_back(option.name);
  const Option<E>& picked = options[choice_index(key, names)];
  if (!picked.value)
    fail(key, "'" + std::string(picked.name) + "' is not implemented yet in this version of hvi");
  return picked.value;
}

template <class E>
E TableReader::choice(std::string_view key, const std::vector<Option<E>>& options) const {
  if (!has(key)) fail_missing(key);
  return *optional_choice(key, options);
}

}  // namespace hvi::deck::detail
