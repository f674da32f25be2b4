// parse_deck: the deck's sections in dependency order (materials before the bodies that name them,
// bodies before the conditions on them), plus the file helpers of parser.hpp.
#include "hvi/deck/parser.hpp"

#include <cstdint>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iterator>

#include "deck_files.hpp"
#include "deck_overrides.hpp"
#include "sections.hpp"
#include "table_reader.hpp"

namespace hvi::deck {

namespace {

// --out wins, then [output] dir as typed (relative to the working directory), then out/<deck stem>.
std::string resolve_output_dir(const std::string& deck_path, const std::string& dir_in_deck,
                               const ParseOptions& options) {
  if (options.output_dir) return *options.output_dir;
  if (!dir_in_deck.empty()) return dir_in_deck;
  return (std::filesystem::path("out") / std::filesystem::path(deck_path).stem()).string();
}

}  // namespace

Model parse_deck(const std::string& path, const FileReader& read, const ParseOptions& options) {
  using namespace detail;
  DeckFiles files(read, path, options.include_dirs);
  const SourceFile deck_file = files.read_deck();
  toml::table root = parse_toml(deck_file.text, path);
  apply_overrides(root, options.overrides);
  const TableReader deck(root, path, "the deck", "");
  deck.reject_unknown_keys({"title", "run", "output", "checkpoint", "sph", "fem", "material", "body", "wall",
                            "contact", "boundary", "initial", "detonation", "fragments", "metrics"});

  Model model;
  model.deck_path = path;
  model.title = deck.optional_string("title").value_or("");
  model.run = parse_run(deck.table("run"));
  if (auto output = deck.optional_table("output")) model.output = parse_output(*output);
  model.output.dir = resolve_output_dir(path, model.output.dir, options);
  if (auto checkpoint = deck.optional_table("checkpoint")) model.checkpoint = parse_checkpoint(*checkpoint);
  if (auto sph = deck.optional_table("sph")) model.sph = parse_sph(*sph);
  if (auto fem = deck.optional_table("fem")) model.fem = parse_fem(*fem);
  model.materials = parse_materials(deck, files);
  model.bodies = parse_bodies(deck, model.materials, model.hybrids);
  const BodyNames names(model.bodies, model.hybrids);
  model.walls = parse_walls(deck);
  model.contacts = parse_contacts(deck, model.bodies, model.materials, model.sph, model.hybrids);
  model.boundaries = parse_boundaries(deck, names);
  model.initials = parse_initials(deck, names);
  model.detonations = parse_detonations(deck, model.bodies, model.materials);
  if (auto fragments = deck.optional_table("fragments"))
    model.fragments = parse_fragments(*fragments, model.bodies, model.materials, model.hybrids);
  if (auto metrics = deck.optional_table("metrics"))
    model.metrics = parse_metrics(*metrics, model.bodies, model.hybrids);
  model.sources = files.sources();
  if (!options.overrides.empty()) {
    std::string lines;
    for (const std::string& assignment : options.overrides) lines += assignment + "\n";
    model.sources.emplace_back(kOverridesSource, std::move(lines));
  }
  return model;
}

std::vector<std::string> overrides_of(const std::vector<std::pair<std::string, std::string>>& sources) {
  std::vector<std::string> overrides;
  if (sources.empty() || sources.back().first != kOverridesSource) return overrides;
  const std::string& lines = sources.back().second;
  for (std::size_t start = 0, end; (end = lines.find('\n', start)) != std::string::npos; start = end + 1)
    overrides.push_back(lines.substr(start, end - start));
  return overrides;
}

FileReader local_file_reader() {
  return [](const std::string& path) -> std::optional<std::string> {
    std::error_code error;
    if (!std::filesystem::is_regular_file(path, error)) return std::nullopt;
    std::ifstream in(path, std::ios::binary);
    if (!in) return std::nullopt;
    std::string text{std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>()};
    if (in.bad()) return std::nullopt;
    return text;
  };
}

std::vector<std::string> default_include_dirs() { return {HVI_INSTALL_DECKS, HVI_SOURCE_DIR "/decks"}; }

std::string source_digest(const Model& model) {
  constexpr std::uint64_t kOffsetBasis = 14695981039346656037ull;
  constexpr std::uint64_t kPrime = 1099511628211ull;
  std::uint64_t hash = kOffsetBasis;
  const auto mix = [&hash](std::string_view bytes) {
    for (unsigned char byte : bytes) hash = (hash ^ byte) * kPrime;
    // A NUL after each part keeps ("ab", "c") and ("a", "bc") apart.
    hash = (hash ^ 0u) * kPrime;
  };
  for (const auto& [name, text] : model.sources) {
    mix(name);
    mix(text);
  }
  char hex[17];
  std::snprintf(hex, sizeof hex, "%016llx", static_cast<unsigned long long>(hash));
  return hex;
}

}  // namespace hvi::deck
