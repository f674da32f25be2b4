#pragma once
// Line-by-line reading of a mesh file with located errors, shared by the Gmsh and LS-DYNA readers,
// and the checks both apply once the elements are read.
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::geometry::detail {

class MeshText {
 public:
  MeshText(const std::string& text, std::string file);

  // Moves to the next line (without its line break or a trailing '\r'); false at the end.
  bool next_line();
  std::string_view line() const { return line_; }
  int line_number() const { return line_number_; }
  const std::string& file() const { return file_; }

  SourceLocation here() const { return {file_, line_number_, 0}; }
  [[noreturn]] void fail(const std::string& message) const;
  [[noreturn]] void fail_at(int line, const std::string& message) const;

 private:
  std::string_view text_;
  std::size_t next_ = 0;
  std::string file_;
  std::string_view line_;
  int line_number_ = 0;
};

std::string_view trim(std::string_view s);
std::vector<std::string_view> split_words(std::string_view line);
std::vector<std::string_view> split_commas(std::string_view line);

// One field of an LS-DYNA keyword card: its text without blanks and its 1-based column.
struct CardField {
  std::string_view text;
  int column = 0;
};

// The fields of an LS-DYNA keyword card (a *NODE, *ELEMENT_SOLID or material card): split at commas
// when it has any ("free format"), else cut at fixed column widths, the last width repeating to the
// card's end. At least at_least fields, blank ones empty (a fixed-width blank field keeps its
// column, so a message about it can point there; a blank comma field has column 0).
std::vector<CardField> split_card(std::string_view card, const std::vector<int>& widths, std::size_t at_least = 0);

// The whole token as a number, or nullopt (no partial parses: "1.5x" is not a number).
std::optional<double> to_double(std::string_view token);
std::optional<std::int64_t> to_integer(std::string_view token);

// What a reader collects: nodes by their file id, hexahedra by their node ids, with the line each
// element was read on.
struct RawMesh {
  std::vector<std::int64_t> node_id;
  std::vector<Vec3> node;
  std::vector<int> node_line;
  std::vector<std::int64_t> element_id;
  std::vector<std::array<std::int64_t, 8>> element_nodes;
  std::vector<int> element_line;
};

// Resolves node ids (fails at the line of a node id defined twice, and at the element's line for an
// id no node has or a node repeated in one element), keeps only the nodes hexahedra use, in file order, and fails at the first element
// whose corner Jacobian is not positive.
HexMesh assemble_imported_mesh(const RawMesh& raw, const MeshText& text);

}  // namespace hvi::geometry::detail
