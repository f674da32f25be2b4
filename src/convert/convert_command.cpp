// `hvi convert` (convert_command.hpp): every rank reads and converts (the same input gives the same
// error everywhere), rank 0 writes the deck and its geometry files.
#include "hvi/convert/convert_command.hpp"

#include <filesystem>
#include <fstream>

#include "hvi/core/log.hpp"

namespace hvi::convert {

namespace {

// Writes `text` to `path` through a temporary file, so that a failed write leaves no half file.
std::string write_file(const std::filesystem::path& path, const std::string& text) {
  const std::filesystem::path tmp = path.string() + ".tmp";
  {
    std::ofstream out(tmp, std::ios::binary);
    out << text;
    out.flush();
    if (!out) {
      std::error_code ignored;
      std::filesystem::remove(tmp, ignored);
      return "cannot write " + path.string();
    }
  }
  std::error_code error;
  std::filesystem::rename(tmp, path, error);
  return error ? "cannot write " + path.string() + ": " + error.message() : "";
}

}  // namespace

int run_convert_command(const ConvertOptions& options, MPI_Comm comm) {
  if (options.out.empty())
    throw InputError({"command line", 0, 0}, "--out", "hvi convert needs --out DECK.toml (where the deck goes)");
  const std::filesystem::path out(options.out);
  if (out.extension() != ".toml")
    throw InputError({"command line", 0, 0}, "--out", "the deck's name must end in .toml, got '" + options.out + "'");
  const std::vector<Keyword> keywords = read_keyword_file(options.input);
  const ConvertedDeck deck = convert_keywords(keywords, options.input, out.stem().string(), options.units);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string failure;
  if (rank == 0) {
    const std::filesystem::path folder = out.has_parent_path() ? out.parent_path() : std::filesystem::path(".");
    std::error_code ignored;
    std::filesystem::create_directories(folder, ignored);
    for (const auto& [name, text] : deck.files)
      if (failure.empty()) failure = write_file(folder / name, text);
    if (failure.empty()) failure = write_file(out, deck.toml);
  }
  agree_on_root_write_failure(failure, comm);
  for (const std::string& warning : deck.warnings) log_info(warning);
  log_info("converted " + options.input + " (" + std::to_string(keywords.size()) + " keywords) to " + options.out +
           " and " + std::to_string(deck.files.size()) + " geometry file(s) next to it");
  return kExitOk;
}

}  // namespace hvi::convert
