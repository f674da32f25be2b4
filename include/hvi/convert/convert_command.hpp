#pragma once
// `hvi convert MODEL.k --out MODEL.toml [--units SYSTEM]`: an LS-DYNA keyword deck as an hvi deck
// (docs/convert.md). The deck goes to --out, each part's geometry next to it
// (<stem>_<part>.k for hexahedra, <stem>_<part>.csv for SPH particles).
#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

#include "hvi/convert/keyword_file.hpp"

namespace hvi::convert {

struct ConvertOptions {
  std::string input;
  std::string out;    // required
  std::string units = "m-s-kg";
};

// Reads, converts and (rank 0) writes. Returns the exit code; bad input throws InputError on every
// rank alike.
int run_convert_command(const ConvertOptions& options, MPI_Comm comm);

// The deck text and its geometry files (name relative to the deck's folder, contents). `source`
// names the keyword file in the deck's header, `stem` starts the geometry files' names, `units` is
// one of --units' systems.
struct ConvertedDeck {
  std::string toml;
  std::vector<std::pair<std::string, std::string>> files;
  std::vector<std::string> warnings;
};
ConvertedDeck convert_keywords(const std::vector<Keyword>& keywords, const std::string& source,
                               const std::string& stem, const std::string& units);

}  // namespace hvi::convert
