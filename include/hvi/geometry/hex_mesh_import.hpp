#pragma once
// Hexahedral meshes from other pre-processors. Only 8-node hexahedra are read; lower-dimensional
// elements (points, lines, shells) are skipped; nodes no hexahedron uses are dropped. Anything else
// (another format version, binary files, other solid elements, a missing node, a malformed number)
// throws InputError at the file and line concerned.
//
//   Gmsh .msh 4.1 ASCII: $MeshFormat, $Nodes (entity blocks), $Elements (type 5 = 8-node hexahedron);
//     other sections ($Entities, $PhysicalNames, ...) are skipped.
//   LS-DYNA keyword: *NODE (nid I8, x y z E16, as LS-DYNA writes them; or comma-separated) and
//     *ELEMENT_SOLID (eid pid n1..n8 in I8 on one card, or eid pid on the first card and the nodes on a
//     second); other keywords are skipped. Repeated nodes (degenerate wedges, tetrahedra), the long
//     format (I20 / E20) and the I10 format are rejected.
#include <string>

#include "hvi/deck/model.hpp"
#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::geometry {

// `file` names the text in messages.
HexMesh parse_gmsh_msh(const std::string& text, const std::string& file);
HexMesh parse_lsdyna_keyword(const std::string& text, const std::string& file);

// Reads the file and parses it in `format`; InputError when it cannot be read.
HexMesh read_mesh_file(const std::string& path, deck::MeshFormat format);

}  // namespace hvi::geometry
