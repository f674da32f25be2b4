#include "table_reader.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "did_you_mean.hpp"
#include "syntax_error.hpp"
#include "toml_unicode.hpp"

namespace hvi::deck::detail {

namespace {

// "a string", "an integer", ... as in "expected a number, got a string".
std::string type_name(const toml::node& node) {
  switch (node.type()) {
    case toml::node_type::table:
      return "a table";
    case toml::node_type::array:
      return "an array";
    case toml::node_type::string:
      return "a string";
    case toml::node_type::integer:
      return "an integer";
    case toml::node_type::floating_point:
      return "a number";
    case toml::node_type::boolean:
      return "a boolean";
    case toml::node_type::date:
      return "a date";
    case toml::node_type::time:
      return "a time";
    case toml::node_type::date_time:
      return "a date-time";
    case toml::node_type::none:
      break;
  }
  return "nothing";
}

[[noreturn]] void throw_at(const std::string& file, const toml::node& node, const std::string& key,
                           const std::string& message) {
  throw InputError(location_in(file, node.source()), key, message);
}

bool before(const toml::source_position& a, const toml::source_position& b) {
  return a.line != b.line ? a.line < b.line : a.column < b.column;
}

}  // namespace

toml::table parse_toml(const std::string& deck_text, const std::string& file) {
  // A byte-order mark (editors on Windows write one) is not part of the text; toml++ skips it too.
  const std::string text = deck_text.starts_with("\xEF\xBB\xBF") ? deck_text.substr(3) : deck_text;
  if (const TextPosition bad = first_invalid_utf8(text); bad.line > 0) {
    char byte[8];
    std::snprintf(byte, sizeof byte, "0x%02X", static_cast<unsigned char>(bad.character[0]));
    throw InputError({file, bad.line, bad.column}, "",
                     std::string("the text is not UTF-8 here (byte ") + byte + "): save the file as UTF-8");
  }
  const auto refuse = [&](const TextPosition& bad, const std::string& why) {
    const SyntaxContext context = syntax_context(text, bad.line, bad.column);
    throw InputError({file, bad.line, bad.column}, context.key,
                     "unexpected character '" + bad.character + "': " + why + "\n" + context.excerpt);
  };
  if (const TextPosition bad = first_plane16(text); bad.line > 0)
    refuse(bad, "private-use characters of plane 16 (U+100000-U+10FFFF) are not accepted");
  if (const TextPosition bad = first_bare_non_ascii(text); bad.line > 0)
    refuse(bad, "TOML allows characters beyond ASCII only in strings and comments");
  // toml_unicode.hpp: why toml++ is given the text with U+0080-U+FFFF moved to plane 16.
  const bool ascii = std::all_of(text.begin(), text.end(), [](char c) { return static_cast<unsigned char>(c) < 0x80; });
  try {
    toml::table table = toml::parse(ascii ? text : shift_to_plane16(text), std::string_view(file));
    if (!ascii) shift_from_plane16(table);
    return table;
  } catch (const toml::parse_error& error) {
    const SourceLocation at = location_in(file, error.source());
    const SyntaxContext context = syntax_context(text, at.line, at.column);
    std::string message = shift_from_plane16(error.description());
    if (!context.excerpt.empty()) message += "\n" + context.excerpt;
    throw InputError(at, context.key, message);
  }
}

SourceLocation location_in(const std::string& file, const toml::source_region& region) {
  // Only the keys and values `--set` inserted have no position (deck_overrides.hpp).
  if (region.begin.line == 0 && !region.path) return {"--set", 0, 0};
  return {file, static_cast<int>(region.begin.line), static_cast<int>(region.begin.column)};
}

// ---------------------------------------------------------------- Range

bool Range::contains(double x) const {
  const bool above_lo = lo_open ? x > lo : x >= lo;
  const bool below_hi = hi_open ? x < hi : x <= hi;
  return above_lo && below_hi;
}

std::string Range::describe() const {
  if (std::isinf(hi)) return std::string("must be ") + (lo_open ? "> " : ">= ") + format_number(lo);
  return std::string("must be in ") + (lo_open ? "(" : "[") + format_number(lo) + ", " + format_number(hi) +
         (hi_open ? ")" : "]");
}

std::string format_number(double x) {
  char text[32];
  std::snprintf(text, sizeof text, "%g", x);
  return text;
}

double number_value(const toml::node& node, const std::string& file, const std::string& key) {
  double x = 0.0;
  if (const auto* real = node.as_floating_point())
    x = real->get();
  else if (const auto* integer = node.as_integer())
    x = static_cast<double>(integer->get());
  else
    throw_at(file, node, key, "expected a number, got " + type_name(node));
  if (!std::isfinite(x)) throw_at(file, node, key, "must be a finite number, got " + format_number(x));
  return x;
}

// ---------------------------------------------------------------- TableReader

TableReader::TableReader(const toml::table& table, std::string file, std::string what, std::string prefix)
    : table_(&table), file_(std::move(file)), what_(std::move(what)), prefix_(std::move(prefix)) {}

std::string TableReader::path(std::string_view key) const {
  if (key.empty()) return prefix_;
  return prefix_.empty() ? std::string(key) : prefix_ + "." + std::string(key);
}

void TableReader::reject_unknown_keys(const std::vector<std::string_view>& known) const {
  const toml::key* first_unknown = nullptr;
  for (const auto& [key, value] : *table_) {
    if (std::find(known.begin(), known.end(), key.str()) != known.end()) continue;
    if (!first_unknown || before(key.source().begin, first_unknown->source().begin)) first_unknown = &key;
  }
  if (!first_unknown) return;
  const std::string name(first_unknown->str());
  throw InputError(location_in(file_, first_unknown->source()), path(name),
                   "unknown key '" + name + "' in " + what_ + did_you_mean(name, known));
}

bool TableReader::has(std::string_view key) const { return table_->contains(key); }

const toml::node& TableReader::node(std::string_view key) const { return *table_->get(key); }

double TableReader::number(std::string_view key, Range range) const {
  if (!has(key)) fail_missing(key);
  return *optional_number(key, range);
}

std::optional<double> TableReader::optional_number(std::string_view key, Range range) const {
  if (!has(key)) return std::nullopt;
  const double x = number_value(node(key), file_, path(key));
  if (!range.contains(x)) fail(key, range.describe() + ", got " + format_number(x));
  return x;
}

std::int64_t TableReader::integer(std::string_view key, Range range) const {
  if (!has(key)) fail_missing(key);
  return *optional_integer(key, range);
}

std::optional<std::int64_t> TableReader::optional_integer(std::string_view key, Range range) const {
  if (!has(key)) return std::nullopt;
  const toml::node& value = node(key);
  std::int64_t n = 0;
  if (const auto* integer = value.as_integer()) {
    n = integer->get();
  } else if (const auto* real = value.as_floating_point()) {
    // 1e7 is a float in TOML, but plainly means an integer; 2.5 does not.
    const double x = real->get();
    if (!(std::isfinite(x) && x == std::floor(x) && std::abs(x) < 9.0e18))
      fail(key, "expected an integer, got " + format_number(x));
    n = static_cast<std::int64_t>(x);
  } else {
    fail(key, "expected an integer, got " + type_name(value));
  }
  if (!range.contains(static_cast<double>(n))) fail(key, range.describe() + ", got " + std::to_string(n));
  return n;
}

std::string TableReader::string(std::string_view key) const {
  if (!has(key)) fail_missing(key);
  return *optional_string(key);
}

std::optional<std::string> TableReader::optional_string(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const toml::node& value = node(key);
  const auto* text = value.as_string();
  if (!text) fail(key, "expected a string, got " + type_name(value));
  return text->get();
}

std::optional<bool> TableReader::optional_bool(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const toml::node& value = node(key);
  const auto* flag = value.as_boolean();
  if (!flag) fail(key, "expected true or false, got " + type_name(value));
  return flag->get();
}

std::vector<double> TableReader::numbers(std::string_view key, std::size_t count) const {
  const toml::node& value = node(key);
  const std::string expected = "expected an array of " + std::to_string(count) + " numbers";
  const auto* list = value.as_array();
  if (!list) fail(key, expected + ", got " + type_name(value));
  if (list->size() != count)
    fail(key,
         expected + ", got " + std::to_string(list->size()) + (list->size() == 1 ? " element" : " elements"));
  std::vector<double> out;
  for (const toml::node& element : *list) out.push_back(number_value(element, file_, path(key)));
  return out;
}

Vec3 TableReader::vec3(std::string_view key) const {
  if (!has(key)) fail_missing(key);
  return *optional_vec3(key);
}

std::optional<Vec3> TableReader::optional_vec3(std::string_view key) const {
  return optional_numbers<3>(key);
}

std::optional<Vec3> TableReader::optional_direction(std::string_view key) const {
  std::optional<Vec3> v = optional_vec3(key);
  if (!v) return v;
  const double norm = std::sqrt((*v)[0] * (*v)[0] + (*v)[1] * (*v)[1] + (*v)[2] * (*v)[2]);
  if (norm == 0.0) fail(key, "must be a nonzero vector");
  for (double& component : *v) component /= norm;
  return v;
}

Vec3 TableReader::direction(std::string_view key) const {
  if (!has(key)) fail_missing(key);
  return *optional_direction(key);
}

std::size_t TableReader::choice_index(std::string_view key,
                                      const std::vector<std::string_view>& names) const {
  const std::string value = string(key);
  const auto found = std::find(names.begin(), names.end(), value);
  if (found == names.end())
    fail(key,
         "unknown value '" + value + "'" + did_you_mean(value, names) + " (allowed: " + join(names) + ")");
  return static_cast<std::size_t>(found - names.begin());
}

std::optional<std::vector<std::string>> TableReader::optional_name_list(
    std::string_view key, const std::vector<std::string_view>& allowed) const {
  if (!has(key)) return std::nullopt;
  std::vector<std::string> names;
  for (const toml::node& element : array(key)) {
    const auto* text = element.as_string();
    if (!text) throw_at(file_, element, path(key), "expected a string, got " + type_name(element));
    const std::string& name = text->get();
    if (std::find(allowed.begin(), allowed.end(), name) == allowed.end())
      throw_at(
          file_, element, path(key),
          "unknown value '" + name + "'" + did_you_mean(name, allowed) + " (allowed: " + join(allowed) + ")");
    if (std::find(names.begin(), names.end(), name) != names.end())
      throw_at(file_, element, path(key), "'" + name + "' is listed twice");
    names.push_back(name);
  }
  return names;
}

std::vector<std::string> TableReader::name_list(std::string_view key,
                                                const std::vector<std::string_view>& allowed) const {
  if (!has(key)) fail_missing(key);
  std::vector<std::string> names = *optional_name_list(key, allowed);
  if (names.empty()) fail(key, "must list at least one of " + join(allowed));
  return names;
}

const toml::array& TableReader::array(std::string_view key) const {
  if (!has(key)) fail_missing(key);
  const toml::node& value = node(key);
  const auto* list = value.as_array();
  if (!list) fail(key, "expected an array, got " + type_name(value));
  return *list;
}

TableReader TableReader::table(std::string_view key) const {
  if (!has(key)) fail_here(key, "missing required table '" + std::string(key) + "' in " + what_);
  return *optional_table(key);
}

std::optional<TableReader> TableReader::optional_table(std::string_view key) const {
  if (!has(key)) return std::nullopt;
  const toml::node& value = node(key);
  const auto* sub = value.as_table();
  if (!sub) fail(key, "expected a table, got " + type_name(value));
  const std::string name(key);
  const std::string what = prefix_.empty() ? "[" + name + "]" : "'" + name + "' of " + what_;
  return TableReader(*sub, file_, what, name);
}

std::vector<TableReader> TableReader::array_of_tables(std::string_view key) const {
  if (!has(key)) return {};
  const std::string name(key);
  const toml::node& value = node(key);
  const auto* list = value.as_array();
  if (!list) fail(key, "expected an array of tables ([[" + name + "]]), got " + type_name(value));
  std::vector<TableReader> entries;
  for (const toml::node& element : *list) {
    const auto* entry = element.as_table();
    if (!entry) throw_at(file_, element, path(key), "expected a table, got " + type_name(element));
    const auto* entry_name = entry->get_as<std::string>("name");
    std::string what = "[[" + name + "]] ";
    if (entry_name)
      what.append("'").append(entry_name->get()).append("'");
    else
      what.append("#").append(std::to_string(entries.size() + 1));
    entries.emplace_back(*entry, file_, what, name);
  }
  return entries;
}

SourceLocation TableReader::location() const { return location_in(file_, table_->source()); }

SourceLocation TableReader::location_of(std::string_view key) const { return location_of(node(key)); }

SourceLocation TableReader::location_of(const toml::node& value) const {
  return location_in(file_, value.source());
}

void TableReader::fail(std::string_view key, const std::string& message) const {
  throw InputError(location_of(key), path(key), message);
}

void TableReader::fail_here(std::string_view key, const std::string& message) const {
  throw InputError(location(), path(key), message);
}

void TableReader::fail_missing(std::string_view key) const {
  fail_here(key, "missing required key '" + std::string(key) + "' in " + what_);
}

}  // namespace hvi::deck::detail
