#include "deck_overrides.hpp"

#include <cstdlib>

#include "hvi/core/error.hpp"
#include "table_reader.hpp"

namespace hvi::deck::detail {

namespace {

constexpr std::string_view kPrefix = "--set ";

std::vector<std::string> split_path(const std::string& path) {
  std::vector<std::string> segments;
  std::size_t start = 0;
  while (true) {
    const std::size_t dot = path.find('.', start);
    segments.push_back(path.substr(start, dot == std::string::npos ? std::string::npos : dot - start));
    if (dot == std::string::npos) return segments;
    start = dot + 1;
  }
}

// The entry of an array of tables that `selector` names: by its `name`, else a 0-based index.
toml::table* select_entry(toml::array& entries, const std::string& selector, const std::string& where,
                          const std::string& path) {
  std::string names;
  for (auto& entry : entries) {
    auto* table = entry.as_table();
    if (!table) continue;
    if (const auto name = (*table)["name"].value<std::string>()) {
      if (*name == selector) return table;
      names += (names.empty() ? "" : ", ") + *name;
    }
  }
  char* end = nullptr;
  const long index = std::strtol(selector.c_str(), &end, 10);
  if (!selector.empty() && *end == '\0' && index >= 0 && static_cast<std::size_t>(index) < entries.size()) {
    if (auto* table = entries[static_cast<std::size_t>(index)].as_table()) return table;
  }
  throw InputError({override_source(path), 0, 0}, path,
                   "the deck has no [[" + where + "]] named '" + selector + "'" +
                       (names.empty() ? "" : " (it has: " + names + ")") + " and no entry of that index (0-" +
                       std::to_string(entries.empty() ? 0 : entries.size() - 1) + ")");
}

void apply_override(toml::table& root, const std::string& assignment) {
  const std::size_t equals = assignment.find('=');
  if (equals == std::string::npos || equals == 0)
    throw InputError({"command line", 0, 0}, "--set", "expected PATH=VALUE, got '" + assignment + "'");
  if (assignment.find('\n') != std::string::npos)
    throw InputError({"command line", 0, 0}, "--set", "a --set option is one line: '" + assignment + "'");
  const std::string path = assignment.substr(0, equals);
  const std::vector<std::string> segments = split_path(path);
  for (const std::string& segment : segments)
    if (segment.empty()) throw InputError({override_source(path), 0, 0}, path, "a key in the path is empty");

  // The value as TOML, parsed with the same checks as a deck (its source is "--set PATH").
  toml::table snippet;
  try {
    snippet = parse_toml("value = " + assignment.substr(equals + 1), override_source(path));
  } catch (const InputError& error) {
    throw InputError({override_source(path), 0, 0}, path,
                     "the value is not TOML (" + error.message() +
                         "); a string needs its quotes, e.g. --set 'title=\"a title\"'");
  }
  const toml::node* value = snippet.get("value");
  if (!value) throw InputError({override_source(path), 0, 0}, path, "no value given");

  toml::table* table = &root;
  std::string where;  // the dotted path walked so far, for messages
  for (std::size_t i = 0; i + 1 < segments.size(); ++i) {
    const std::string& key = segments[i];
    where += (where.empty() ? "" : ".") + key;
    toml::node* child = table->get(key);
    if (!child) child = &table->insert_or_assign(key, toml::table{}).first->second;
    if (auto* entries = child->as_array()) {
      if (i + 2 >= segments.size())
        throw InputError({override_source(path), 0, 0}, path,
                         "[[" + where + "]] has several entries: name one and its key, e.g. " + where +
                             ".NAME." + segments.back());
      table = select_entry(*entries, segments[++i], where, path);
      where += "." + segments[i];
    } else if (auto* inner = child->as_table()) {
      table = inner;
    } else {
      throw InputError({override_source(path), 0, 0}, path, "'" + where + "' is a value, not a table");
    }
  }
  if (auto* existing = table->get(segments.back()); existing && existing->is_array_of_tables())
    throw InputError({override_source(path), 0, 0}, path,
                     "[[" + segments.back() + "]] is a list of entries: set a key of one of them");
  table->insert_or_assign(segments.back(), *value);
}

}  // namespace

std::string override_source(const std::string& path) { return std::string(kPrefix) + path; }

void apply_overrides(toml::table& root, const std::vector<std::string>& overrides) {
  for (const std::string& assignment : overrides) apply_override(root, assignment);
}

}  // namespace hvi::deck::detail
