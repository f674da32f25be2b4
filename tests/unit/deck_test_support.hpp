#pragma once
// Deck tests read decks from memory: a map from path to text stands in for the file system.
#include <map>
#include <optional>
#include <string>

#include "hvi/deck/parser.hpp"

namespace hvi::deck {

using Files = std::map<std::string, std::string>;

// Serves the files of `files`; any other path is missing.
inline FileReader memory_reader(const Files& files) {
  return [files](const std::string& path) -> std::optional<std::string> {
    const auto found = files.find(path);
    if (found == files.end()) return std::nullopt;
    return found->second;
  };
}

// Serves the files of `files`, and any other path from disk (include files from decks/).
inline FileReader memory_then_disk_reader(const Files& files) {
  return [memory = memory_reader(files), disk = local_file_reader()](const std::string& path) {
    auto text = memory(path);
    return text ? text : disk(path);
  };
}

}  // namespace hvi::deck
