// Reads a mesh file from disk and hands its text to the reader of its format (hex_mesh_import.hpp).
#include <fstream>
#include <sstream>

#include "hvi/core/error.hpp"
#include "hvi/geometry/hex_mesh_import.hpp"

namespace hvi::geometry {

HexMesh read_mesh_file(const std::string& path, deck::MeshFormat format) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({path, 0, 0}, "", "cannot read mesh file");
  std::ostringstream text;
  text << in.rdbuf();
  return format == deck::MeshFormat::Gmsh ? parse_gmsh_msh(text.str(), path) : parse_lsdyna_keyword(text.str(), path);
}

}  // namespace hvi::geometry
