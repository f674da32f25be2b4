// Card fields by name (keyword_cards.hpp).
#include "keyword_cards.hpp"

#include <cmath>

#include "../geometry/mesh_import_text.hpp"

namespace hvi::convert {

namespace {

using geometry::detail::trim;

}  // namespace

int si_exponent(Dim dim, const Units& u) {
  switch (dim) {
    case Dim::None: return 0;
    case Dim::Length: return u.length;
    case Dim::Time: return u.time;
    case Dim::Mass: return u.mass;
    case Dim::Velocity: return u.length - u.time;
    case Dim::Density: return u.mass - 3 * u.length;
    case Dim::Stress: return u.mass - u.length - 2 * u.time;
    case Dim::Rate: return -u.time;
    case Dim::SpecificHeat: return 2 * u.length - 2 * u.time;
  }
  return 0;
}

double si_factor(Dim dim, const Units& u) { return std::pow(10.0, si_exponent(dim, u)); }

std::optional<double> scaled_number(std::string_view text, int exponent) {
  if (exponent == 0) return geometry::detail::to_double(text);
  // "7.8e-6" scaled by 10^9 is read as "7.8e3": the exponent is moved in the text.
  std::string mantissa(text);
  long shift = exponent;
  const std::size_t e = mantissa.find_first_of("eE");
  if (e != std::string::npos) {
    const auto given = geometry::detail::to_integer(std::string_view(mantissa).substr(e + 1));
    if (!given) return std::nullopt;
    shift += *given;
    mantissa.resize(e);
  }
  if (!geometry::detail::to_double(mantissa)) return std::nullopt;
  return geometry::detail::to_double(mantissa + "e" + std::to_string(shift));
}

CardFields::CardFields(const Keyword& keyword, std::size_t index, std::vector<Field> fields, const Units& units,
                       std::vector<int> widths)
    : keyword_(keyword.name), fields_(std::move(fields)), units_(units) {
  values_.assign(fields_.size(), {});
  columns_.assign(fields_.size(), 0);
  where_ = keyword.where;
  if (index >= keyword.cards.size()) return;
  const Card& card = keyword.cards[index];
  where_ = card.where;
  const auto parts = geometry::detail::split_card(card.text, widths, fields_.size());
  for (std::size_t i = 0; i < fields_.size(); ++i) {
    values_[i] = std::string(parts[i].text);
    columns_[i] = parts[i].column;
  }
}

std::size_t CardFields::index_of(const std::string& name) const {
  for (std::size_t i = 0; i < fields_.size(); ++i)
    if (fields_[i].name == name) return i;
  throw std::logic_error("keyword_cards: " + keyword_ + " has no field " + name);
}

bool CardFields::given(const std::string& name) const { return !values_[index_of(name)].empty(); }

std::string CardFields::text(const std::string& name) const { return values_[index_of(name)]; }

double CardFields::number(const std::string& name, double fallback) const {
  const std::size_t i = index_of(name);
  if (values_[i].empty()) return fallback * si_factor(fields_[i].dim, units_);
  const auto value = scaled_number(values_[i], si_exponent(fields_[i].dim, units_));
  if (!value || !std::isfinite(*value)) fail(name, "expected a number, got '" + values_[i] + "'");
  return *value;
}

std::int64_t CardFields::integer(const std::string& name, std::int64_t fallback) const {
  const std::size_t i = index_of(name);
  if (values_[i].empty()) return fallback;
  if (const auto value = geometry::detail::to_integer(values_[i])) return *value;
  // LS-DYNA reads "1.0" in an integer field as 1.
  const auto real = geometry::detail::to_double(values_[i]);
  if (real && std::floor(*real) == *real && std::abs(*real) < 9e15) return static_cast<std::int64_t>(*real);
  fail(name, "expected an integer, got '" + values_[i] + "'");
}

void CardFields::fail(const std::string& name, const std::string& message) const {
  SourceLocation at = where_;
  at.column = columns_[index_of(name)];
  throw InputError(at, keyword_ + " " + name, message);
}

std::vector<std::int64_t> integer_list(const Keyword& keyword, std::size_t first, int width) {
  std::vector<std::int64_t> out;
  for (std::size_t c = first; c < keyword.cards.size(); ++c) {
    for (const auto& field : geometry::detail::split_card(keyword.cards[c].text, {width})) {
      if (field.text.empty()) continue;
      const auto value = geometry::detail::to_integer(field.text);
      if (!value) {
        SourceLocation at = keyword.cards[c].where;
        at.column = field.column;
        throw InputError(at, keyword.name, "expected an integer id, got '" + std::string(field.text) + "'");
      }
      if (*value != 0) out.push_back(*value);
    }
  }
  return out;
}

}  // namespace hvi::convert
