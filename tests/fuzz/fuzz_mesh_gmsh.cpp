// The Gmsh .msh mesh reader on any text.
#include <cstddef>
#include <cstdint>
#include <string>

#include "hvi/core/error.hpp"
#include "hvi/geometry/hex_mesh_import.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    hvi::geometry::parse_gmsh_msh(text, "mesh.msh");
  } catch (const hvi::InputError&) {
  }
  return 0;
}
