// The cases of a sweep: --vary specifications, their combinations, and each case's --set options.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "case_runner.hpp"
#include "hvi/core/error.hpp"
#include "hvi/sweep/sweep.hpp"

namespace hvi::sweep {

namespace {

[[noreturn]] void bad_variation(const std::string& spec, const std::string& message) {
  throw InputError({"command line", 0, 0}, "--vary", message + " (in '" + spec + "')");
}

std::string trimmed(const std::string& s) {
  const auto first = s.find_first_not_of(" \t");
  if (first == std::string::npos) return "";
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

bool as_number(const std::string& text, double& x) {
  char* end = nullptr;
  x = std::strtod(text.c_str(), &end);
  return !text.empty() && *end == '\0' && std::isfinite(x);
}

std::vector<std::string> range_values(const std::string& spec, const std::string& range) {
  const auto first = range.find(':');
  const auto second = range.find(':', first + 1);
  double start = 0, stop = 0, step = 0;
  if (second == std::string::npos || range.find(':', second + 1) != std::string::npos ||
      !as_number(trimmed(range.substr(0, first)), start) ||
      !as_number(trimmed(range.substr(first + 1, second - first - 1)), stop) ||
      !as_number(trimmed(range.substr(second + 1)), step))
    bad_variation(spec, "a range is START:STOP:STEP, three numbers");
  if (step == 0 || (stop - start) * step < 0)
    bad_variation(spec, "the STEP must lead from START to STOP");
  const double steps = (stop - start) / step;
  if (steps > 10000) bad_variation(spec, "more than 10 000 values");
  // STOP is included when the steps reach it to round-off; each value is START + k STEP (no
  // accumulated sums), rounded to the decimals the range is written with.
  const auto count = static_cast<long>(std::floor(steps + 1e-9)) + 1;
  std::vector<std::string> values;
  for (long k = 0; k < count; ++k) {
    double x = start + static_cast<double>(k) * step;
    const double scale = std::pow(10.0, 12 - std::floor(std::log10(std::max({std::abs(start), std::abs(stop), std::abs(step)}))));
    x = std::round(x * scale) / scale;
    values.push_back(detail::number_text(x));
  }
  return values;
}

std::vector<std::string> list_values(const std::string& spec, const std::string& list) {
  const char separator = list.find(';') != std::string::npos ? ';' : ',';
  std::vector<std::string> values;
  std::size_t start = 0;
  while (true) {
    const std::size_t end = list.find(separator, start);
    const std::string value = trimmed(list.substr(start, end == std::string::npos ? std::string::npos : end - start));
    if (value.empty()) bad_variation(spec, "an empty value in the list");
    values.push_back(value);
    if (end == std::string::npos) return values;
    start = end + 1;
  }
}

}  // namespace

Variation parse_variation(const std::string& spec, const std::vector<std::string>& sets) {
  const std::size_t equals = spec.find('=');
  if (equals == std::string::npos || equals == 0)
    bad_variation(spec, "expected NAME=START:STOP:STEP or NAME=V1,V2,...");
  Variation variation;
  variation.name = trimmed(spec.substr(0, equals));
  const std::string values = spec.substr(equals + 1);
  const bool is_range = values.find(':') != std::string::npos && values.find_first_of("[{\"'") == std::string::npos;
  variation.values = is_range ? range_values(spec, values) : list_values(spec, values);
  for (const std::string& set : sets)
    if (set.find("{" + variation.name + "}") != std::string::npos) variation.variable = true;
  if (!variation.variable && variation.name.find('.') == std::string::npos && variation.name != "title")
    bad_variation(spec, "'" + variation.name +
                            "' is neither a deck path (table.key, e.g. run.end_time) nor a {" + variation.name +
                            "} in a --set value");
  return variation;
}

std::vector<Case> all_cases(const std::vector<Variation>& variations) {
  std::vector<Case> cases{Case{}};
  for (const Variation& variation : variations) {
    std::vector<Case> longer;
    for (const Case& partial : cases)
      for (const std::string& value : variation.values) {
        Case next = partial;
        next.push_back(value);
        longer.push_back(std::move(next));
      }
    cases = std::move(longer);
  }
  return cases;
}

std::vector<std::string> case_overrides(const std::vector<Variation>& variations, const Case& values,
                                        const std::vector<std::string>& sets) {
  std::vector<std::string> overrides;
  for (std::string set : sets) {
    for (std::size_t v = 0; v < variations.size(); ++v) {
      if (!variations[v].variable) continue;
      const std::string placeholder = "{" + variations[v].name + "}";
      for (std::size_t at; (at = set.find(placeholder)) != std::string::npos;)
        set.replace(at, placeholder.size(), values[v]);
    }
    overrides.push_back(std::move(set));
  }
  for (std::size_t v = 0; v < variations.size(); ++v)
    if (!variations[v].variable) overrides.push_back(variations[v].name + "=" + values[v]);
  return overrides;
}

}  // namespace hvi::sweep
