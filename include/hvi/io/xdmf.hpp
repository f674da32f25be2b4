#pragma once
// output.xdmf: a temporal collection of every field output so far (docs/output.md). Rank 0 rewrites the
// whole file after each output (written to a temporary name, then renamed), so it is always complete.
#include <cstdint>
#include <string>
#include <vector>

namespace hvi::io {

// UInt64 is declared to readers as a signed 64-bit integer: ParaView narrows unsigned 64-bit data
// to 32 bits, while the ids it holds stay far below 2^63.
enum class XdmfNumber { Float64, Int64, UInt64, Int32, UInt8 };

struct XdmfAttribute {
  std::string name;     // shown in ParaView, e.g. "velocity"
  std::string dataset;  // path inside the HDF5 file, e.g. "/particles/velocity"
  int components = 1;   // 1: Scalar, 3: Vector, 6: Tensor6 (symmetric)
  XdmfNumber number = XdmfNumber::Float64;
};

// Particles are a Polyvertex grid with one vertex per point, listed in a [points] int64 dataset
// (0..N-1): ParaView's Xdmf3 readers build no cells (and show nothing) for a Polyvertex topology
// without that list; meshes are a Hexahedron grid with a [cells, 8] connectivity.
enum class XdmfTopology { Polyvertex, Hexahedron };

struct XdmfGrid {
  std::string name;         // "particles" or "mesh"
  std::int64_t points = 0;  // particles, or mesh nodes
  std::int64_t cells = 0;   // mesh elements (0 for particles)
  std::string geometry;     // dataset of [points, 3] float64 positions
  std::string topology;     // Polyvertex: [points] int64 vertex list; Hexahedron: [cells, 8] int64 connectivity
  std::vector<XdmfAttribute> point_attributes;  // one value per point
  std::vector<XdmfAttribute> cell_attributes;   // one value per cell (mesh only)
  XdmfTopology topology_type = XdmfTopology::Polyvertex;
};

struct XdmfStep {
  double time = 0.0;
  std::string file;  // HDF5 file name relative to output.xdmf
  std::vector<XdmfGrid> grids;
};

// Writes the whole collection to `path` (temporary file + rename). Grids without items (no points,
// or a mesh without cells) are left out, being absent from the HDF5 file; a step with none is left
// out. When every step shows one grid, the same one, each step is that grid; otherwise every step
// is a spatial collection, because ParaView reads all steps the way the first one is built.
// Throws std::invalid_argument for an attribute of other than 1, 3 or 6 components and
// std::runtime_error when the file cannot be written.
void write_xdmf(const std::string& path, const std::vector<XdmfStep>& steps);

// The Cauchy stress sigma = s - p I of a deviator in the state's Voigt order (xx, yy, zz, yz, xz, xy)
// in the component order ParaView reads a Tensor6 in: xx, yy, zz, xy, yz, xz.
inline void cauchy_tensor6(const double* deviator, double pressure, double* out) {
  constexpr int from_voigt[6] = {0, 1, 2, 5, 3, 4};
  for (int k = 0; k < 6; ++k) out[k] = deviator[from_voigt[k]] - (k < 3 ? pressure : 0.0);
}

}  // namespace hvi::io
