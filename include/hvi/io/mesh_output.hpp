#pragma once
// Field outputs of the hexahedral mesh (docs/output.md "Hexahedral mesh"): the /mesh datasets of one
// output file, written collectively, and the matching XDMF grid (Hexahedron topology).
#include <cstdint>
#include <span>
#include <string>
#include <vector>

#include "hvi/fem/element_set.hpp"
#include "hvi/fem/node_set.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/io/xdmf.hpp"

namespace hvi::io {

struct MeshOutputInput {
  const fem::NodeSet* nodes = nullptr;
  const fem::ElementSet* elements = nullptr;
  std::span<const double> node_velocity;        // v^n of the owned nodes [3 n_owned]
  std::span<const std::int64_t> node_file_row;  // file row of every local node (owned and ghost)
  int rank = 0;
};

// Writes /mesh/* for the owned nodes and elements (connectivity as rows of /mesh/node_*). Element
// fields of B-bar elements are the means over their Gauss points. Collective. Nothing is written
// when the whole mesh is empty.
void write_mesh(H5File& file, const MeshOutputInput& in);

// The XDMF grid of an output file written by write_mesh.
XdmfGrid mesh_grid(std::int64_t nodes, std::int64_t elements);

}  // namespace hvi::io
