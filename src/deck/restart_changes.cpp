#include "hvi/deck/restart_changes.hpp"

#include <algorithm>
#include <set>
#include <sstream>

#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"
#include "table_reader.hpp"

namespace hvi::deck {

namespace {

// Top-level tables of the deck a restart takes from the deck given now.
const std::set<std::string, std::less<>> kRunControl = {"title", "run", "output", "checkpoint", "fragments", "metrics"};

struct Change {
  std::string key;                          // dotted path ("body.spacing")
  std::string entry;                        // "[[body]] 'plate'" for an entry of a table array
  std::string stored, now;                  // the values as written, or "absent"
  const toml::node* where_now = nullptr;    // what to point at in the deck given now
};

// A value as the user wrote it (its text in `source`, when it sits on one line), else as TOML prints it.
std::string text_of(const toml::node* node, const std::string& source) {
  if (!node) return "absent";
  if (node->is_table()) return "a table";
  if (const auto* array = node->as_array()) {
    if (array->is_array_of_tables()) return array->size() == 1 ? "1 entry" : std::to_string(array->size()) + " entries";
  }
  const toml::source_region& region = node->source();
  if (region.begin.line == region.end.line && region.end.column > region.begin.column) {
    std::size_t start = 0;
    for (toml::source_index line = 1; line < region.begin.line && start != std::string::npos; ++line)
      start = source.find('\n', start) == std::string::npos ? std::string::npos : source.find('\n', start) + 1;
    if (start != std::string::npos && start + region.end.column - 1 <= source.size())
      return source.substr(start + region.begin.column - 1, region.end.column - region.begin.column);
  }
  std::ostringstream out;
  node->visit([&out](const auto& value) { out << value; });
  return out.str();
}

std::string joined(const std::string& path, std::string_view key) {
  return path.empty() ? std::string(key) : path + "." + std::string(key);
}

std::string entry_name(const std::string& key, const toml::node& entry, std::size_t index) {
  const auto* table = entry.as_table();
  const auto* name = table ? table->get_as<std::string>("name") : nullptr;
  std::string text = "[[" + key + "]] ";
  if (name) return text.append("'").append(name->get()).append("'");
  return text.append("#").append(std::to_string(index + 1));
}

bool same_value(const toml::node& a, const toml::node& b) {
  if (a.is_number() && b.is_number()) return a.value<double>() == b.value<double>();
  if (a.type() != b.type()) return false;
  bool same = false;
  a.visit([&](const auto& x) {
    using T = std::decay_t<decltype(x)>;
    if constexpr (toml::is_value<T>) same = x.get() == b.as<typename T::value_type>()->get();
  });
  return same;
}

// One file's two versions; the texts quote the values in messages.
class Comparison {
 public:
  Comparison(const std::string& stored_text, const std::string& now_text) : stored_text_(stored_text), now_text_(now_text) {}

  std::optional<Change> tables(const toml::table& stored, const toml::table& now, const std::string& path,
                               const std::string& entry, bool top_level) const {
    // The keys in the order the deck given now has them, then those only the stored deck has.
    std::vector<std::string> keys;
    for (const auto& [key, value] : now) keys.emplace_back(key.str());
    for (const auto& [key, value] : stored)
      if (!now.contains(key.str())) keys.emplace_back(key.str());
    for (const std::string& key : keys) {
      if (top_level && kRunControl.contains(key)) continue;
      if (auto change = nodes(stored.get(key), now.get(key), joined(path, key), entry, &now)) return change;
    }
    return std::nullopt;
  }

 private:
  std::optional<Change> nodes(const toml::node* stored, const toml::node* now, const std::string& path,
                              const std::string& entry, const toml::node* parent_now) const {
    const auto differ = [&]() {
      return Change{path, entry, text_of(stored, stored_text_), text_of(now, now_text_), now ? now : parent_now};
    };
    if (!stored || !now) return differ();
    if (stored->is_table() && now->is_table()) return tables(*stored->as_table(), *now->as_table(), path, entry, false);
    if (stored->is_array() && now->is_array()) {
      const toml::array& a = *stored->as_array();
      const toml::array& b = *now->as_array();
      if (a.size() != b.size()) return differ();
      const std::string key = path.substr(path.rfind('.') + 1);
      for (std::size_t i = 0; i < a.size(); ++i) {
        // Entries of a table array keep the key path ("body.spacing") and name their entry.
        const bool entries = a[i].is_table() && b[i].is_table();
        const std::string item = entries ? path : path + "[" + std::to_string(i) + "]";
        if (auto change = nodes(&a[i], &b[i], item, entries ? entry_name(key, b[i], i) : entry, now)) return change;
      }
      return std::nullopt;
    }
    if (stored->is_table() || now->is_table() || stored->is_array() || now->is_array() || !same_value(*stored, *now))
      return differ();
    return std::nullopt;
  }

  const std::string& stored_text_;
  const std::string& now_text_;
};

[[noreturn]] void refuse(const Change& change, const std::string& file, const std::string& stored_file,
                         const std::string& checkpoint) {
  std::string message = "a restart cannot change the physics: " + change.stored + " in the deck stored in " +
                        checkpoint + (stored_file.empty() ? "" : " (" + stored_file + ")") + ", " + change.now +
                        " now" + (change.entry.empty() ? "" : " (" + change.entry + ")") +
                        ". The restart continues the model the checkpoint holds; only [run], [output], "
                        "[checkpoint], [fragments] and [metrics] may change. Undo the change, or start a new run";
  const SourceLocation at = change.where_now ? detail::location_in(file, change.where_now->source())
                                             : SourceLocation{file, 0, 0};
  throw InputError(at, change.key, message);
}

bool is_toml(const std::string& path) { return path.size() >= 5 && path.ends_with(".toml"); }

}  // namespace

void refuse_physics_changes(const Model& stored, const Model& now, const std::string& checkpoint) {
  if (stored.sources.empty() || now.sources.empty()) return;
  // --set's options, the sources' last entry when there are any: those that change the model
  // compare as they were typed; those of the run-control tables may change, as in the deck.
  const auto overrides = [](const Model& model) {
    std::vector<std::string> physics;
    for (const std::string& line : overrides_of(model.sources)) {
      const std::string table = line.substr(0, line.find_first_of(".="));
      if (table != "run" && table != "output" && table != "checkpoint" && table != "fragments" && table != "metrics")
        physics.push_back(line);
    }
    return physics;
  };
  const auto listed = [](const std::vector<std::string>& lines) {
    if (lines.empty()) return std::string("no --set");
    std::string out;
    for (const std::string& line : lines) out += (out.empty() ? "--set " : " --set ") + line;
    return out;
  };
  if (overrides(stored) != overrides(now))
    throw InputError({"command line", 0, 0}, "--set",
                     "the run in " + checkpoint + " started with " + listed(overrides(stored)) + ", this restart has " +
                         listed(overrides(now)) +
                         " (not counting [run], [output], [checkpoint], [fragments] and [metrics]): a restart takes "
                         "the --set options of the run it continues");
  const auto files = [](const Model& model) {
    return model.sources.size() - (model.sources.back().first == kOverridesSource ? 1 : 0);
  };
  // The deck itself, its run-control tables left out.
  {
    const toml::table a = detail::parse_toml(stored.sources.front().second, stored.sources.front().first);
    const toml::table b = detail::parse_toml(now.sources.front().second, now.sources.front().first);
    const Comparison deck(stored.sources.front().second, now.sources.front().second);
    if (auto change = deck.tables(a, b, "", "", true)) refuse(*change, now.sources.front().first, "", checkpoint);
  }
  // The same keys read the same include files, in the same order (a different count would have
  // shown as a changed key above); each compares whole.
  const std::size_t includes = std::min(files(stored), files(now));
  for (std::size_t i = 1; i < includes; ++i) {
    const auto& [stored_path, stored_text] = stored.sources[i];
    const auto& [now_path, now_text] = now.sources[i];
    if (stored_text == now_text) continue;
    if (is_toml(now_path)) {
      const toml::table a = detail::parse_toml(stored_text, stored_path);
      const toml::table b = detail::parse_toml(now_text, now_path);
      if (auto change = Comparison(stored_text, now_text).tables(a, b, "", "", false))
        refuse(*change, now_path, stored_path, checkpoint);
    } else {
      refuse({"", "", "its text", "different text", nullptr}, now_path, stored_path, checkpoint);
    }
  }
}

}  // namespace hvi::deck
