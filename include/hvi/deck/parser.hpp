#pragma once
// TOML deck -> validated Model (docs/deck.md). No physics here: only structure, types, ranges and names.
// Every problem throws hvi::InputError naming file, line, column and key.
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::deck {

// Returns the text of a file, or nullopt when it cannot be read. The application passes a reader
// that reads on rank 0 and broadcasts, so every rank parses the same text and fails the same way.
using FileReader = std::function<std::optional<std::string>(const std::string& path)>;

// Reads from the local file system (tests, serial tools).
FileReader local_file_reader();

struct ParseOptions {
  // Folders searched for [[material]] include files after the deck's own folder
  // (the installed decks/ folder, then the source tree's decks/).
  std::vector<std::string> include_dirs;
  // --out from the command line; wins over [output] dir.
  std::optional<std::string> output_dir;
  // --set PATH=VALUE from the command line, in order: deck keys replaced or added before the deck
  // is validated (docs/deck.md "Changing a deck from the command line"). The model's sources end
  // with them as one more "file", kOverridesSource, one per line, so that a checkpoint keeps them.
  std::vector<std::string> overrides;
};

inline constexpr const char* kOverridesSource = "--set";

// The --set options a model was parsed with (its kOverridesSource entry), in order; none without one.
std::vector<std::string> overrides_of(const std::vector<std::pair<std::string, std::string>>& sources);

// Parses and validates the deck at `path`. Model::sources lists every file read, deck first.
Model parse_deck(const std::string& path, const FileReader& read, const ParseOptions& options = {});

// Parses and validates a standalone material file (docs/deck.md "A material file"; `hvi material`), with
// the same keys and messages as when a deck includes it. The name is the file's `name`, else its
// stem. Throws InputError "cannot read material file" when `read` has no text for `path`.
Material parse_material_file(const std::string& path, const FileReader& read);

// The default include search path: HVI_INSTALL_DECKS, then HVI_SOURCE_DIR/decks.
std::vector<std::string> default_include_dirs();

// 64-bit FNV-1a digest of the model's sources (file names and texts), as 16 hex digits.
std::string source_digest(const Model& model);

}  // namespace hvi::deck
