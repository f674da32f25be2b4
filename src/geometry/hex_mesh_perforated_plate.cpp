// A perforated plate (hex_mesh_generators.hpp): one plate_with_hole tile per cell of the pattern,
// merged where the tiles meet.
#include <algorithm>
#include <cmath>
#include <unordered_map>

#include "hvi/core/cell_grid.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

HexMesh mesh_perforated_plate(const deck::Shape& plate, double spacing) {
  const AxisFrame frame = make_axis_frame(plate.center, plate.axis);
  const double hx = 0.5 * plate.size[0], hy = 0.5 * plate.size[1];
  // Nodes by the cell of a millionth of the pitch; a tile's node is one of an earlier tile's when it
  // lies within that distance of it (they are the same point computed in two tiles' frames).
  const double tolerance = 1e-6 * plate.pitch;
  const double inv_cell = 1.0 / tolerance;
  std::unordered_map<std::uint64_t, std::vector<NodeIndex>> cells;
  HexMesh mesh;
  const auto node_of = [&](const Vec3& x) {
    const CellCoord home = cell_of(x.data(), inv_cell);
    for (int dx = -1; dx <= 1; ++dx)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dz = -1; dz <= 1; ++dz) {
          const auto it = cells.find(morton_key({home[0] + dx, home[1] + dy, home[2] + dz}));
          if (it == cells.end()) continue;
          for (const NodeIndex n : it->second) {
            const Vec3& y = mesh.node[n];
            if (std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]) <= tolerance) return n;
          }
        }
    const NodeIndex n = static_cast<NodeIndex>(mesh.node.size());
    mesh.node.push_back(x);
    cells[morton_key(home)].push_back(n);
    return n;
  };
  std::vector<NodeIndex> holes;
  for (int j = 0; j < plate.holes[1]; ++j)
    for (int i = 0; i < plate.holes[0]; ++i) {
      deck::Shape tile = plate;
      tile.kind = deck::ShapeKind::PlateWithHole;
      tile.size = {plate.pitch, plate.pitch};
      tile.center = frame.to_world({-hx + (i + 0.5) * plate.pitch, -hy + (j + 0.5) * plate.pitch, 0.0});
      const HexMesh part = mesh_plate_with_hole(tile, spacing);
      std::vector<NodeIndex> renumber(part.node.size());
      for (std::size_t n = 0; n < part.node.size(); ++n) renumber[n] = node_of(part.node[n]);
      for (HexNodes element : part.element) {
        for (NodeIndex& n : element) n = renumber[n];
        mesh.element.push_back(element);
      }
      for (const NodeIndex n : part.node_sets.at("hole")) holes.push_back(renumber[n]);
    }
  std::sort(holes.begin(), holes.end());
  mesh.node_sets["hole"] = holes;
  // The plate's own edges (each tile's outer edge is mostly inside the plate).
  std::vector<NodeIndex> edge;
  for (std::size_t n = 0; n < mesh.node.size(); ++n) {
    const Vec3 local = frame.to_local(mesh.node[n]);
    if (std::abs(std::abs(local[0]) - hx) <= tolerance || std::abs(std::abs(local[1]) - hy) <= tolerance)
      edge.push_back(static_cast<NodeIndex>(n));
  }
  mesh.node_sets["outer_edge"] = edge;
  return mesh;
}

}  // namespace hvi::geometry
