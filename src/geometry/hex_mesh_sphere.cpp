// Cubed sphere: a central cube of n^3 cells and, on each of its 6 faces, a block of n x n x radial
// cells out to the sphere. Nodes are numbered by the cube's integer lattice (core) and by the
// lattice points of the cube's surface times the layer (shell), so blocks share nodes exactly.
#include <cmath>
#include <map>
#include <numbers>

#include "hex_mesh_sections.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

namespace {

// Half-width of the core cube as a fraction of the radius: its cells and the radial cells at the
// cube's corners (gap R (1 - f sqrt 3)) both come out about half the spacing.
constexpr double kCubeFraction = 0.4;

using Lattice = std::array<int, 3>;

}  // namespace

HexMesh mesh_sphere(const deck::Shape& sphere, double spacing) {
  const double radius = sphere.radius;
  const int n = detail::cells_along(0.5 * std::numbers::pi * radius, spacing);  // a face spans 90 degrees
  const int layers = detail::cells_along((1.0 - kCubeFraction) * radius, spacing);
  const double half = kCubeFraction * radius;
  HexMesh mesh;
  const auto core = [n](const Lattice& p) { return static_cast<NodeIndex>((p[2] * (n + 1) + p[1]) * (n + 1) + p[0]); };
  // Relative to the centre.
  const auto cube_point = [&](const Lattice& p) {
    return Vec3{half * (2.0 * p[0] / n - 1), half * (2.0 * p[1] / n - 1), half * (2.0 * p[2] / n - 1)};
  };
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const Vec3 local = cube_point({i, j, k});
        mesh.node.push_back({sphere.center[0] + local[0], sphere.center[1] + local[1], sphere.center[2] + local[2]});
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i)
        mesh.element.push_back({core({i, j, k}), core({i + 1, j, k}), core({i + 1, j + 1, k}), core({i, j + 1, k}),
                                core({i, j, k + 1}), core({i + 1, j, k + 1}), core({i + 1, j + 1, k + 1}),
                                core({i, j + 1, k + 1})});

  // The cube's surface lattice points, each once (edges and corners belong to several faces).
  std::map<Lattice, NodeIndex> surface;
  std::vector<Lattice> surface_points;
  const auto surface_index = [&](const Lattice& p) {
    const auto [it, added] = surface.try_emplace(p, static_cast<NodeIndex>(surface_points.size()));
    if (added) surface_points.push_back(p);
    return it->second;
  };
  // Face (d, side): lattice coordinate d fixed at 0 or n; (a, b) = (d + 1, d + 2) mod 3 make
  // (e_a, e_b, e_d) right-handed, so (u, v) runs counter-clockwise seen from outside on the + side
  // and is swapped on the - side.
  struct FaceCell {
    std::array<NodeIndex, 4> corners;  // surface indices, counter-clockwise seen from outside
  };
  std::vector<FaceCell> cells;
  for (int d = 0; d < 3; ++d)
    for (int side = 0; side < 2; ++side) {
      const int a = (d + 1) % 3, b = (d + 2) % 3;
      const auto at = [&](int u, int v) {
        Lattice p;
        p[d] = side == 1 ? n : 0;
        p[a] = side == 1 ? u : v;
        p[b] = side == 1 ? v : u;
        return surface_index(p);
      };
      for (int v = 0; v < n; ++v)
        for (int u = 0; u < n; ++u) cells.push_back({{at(u, v), at(u + 1, v), at(u + 1, v + 1), at(u, v + 1)}});
    }

  // Shell nodes: straight lines from the cube point to an equiangular point on the sphere (the
  // cube coordinate c maps to the direction tan(pi/4 c / half), the same from every face).
  const NodeIndex shell = static_cast<NodeIndex>(mesh.node.size());
  const NodeIndex per_layer = static_cast<NodeIndex>(surface_points.size());
  for (int layer = 1; layer <= layers; ++layer)
    for (const Lattice& p : surface_points) {
      const Vec3 inner = cube_point(p);
      Vec3 direction;
      for (int i = 0; i < 3; ++i) direction[i] = std::tan(0.25 * std::numbers::pi * inner[i] / half);
      const double length = std::sqrt(direction[0] * direction[0] + direction[1] * direction[1] +
                                      direction[2] * direction[2]);
      const double t = static_cast<double>(layer) / layers;
      Vec3 x;
      for (int i = 0; i < 3; ++i) x[i] = sphere.center[i] + inner[i] + t * (radius * direction[i] / length - inner[i]);
      mesh.node.push_back(x);
    }
  const auto node = [&](NodeIndex s, int layer) {
    return layer == 0 ? core(surface_points[s]) : shell + (layer - 1) * per_layer + s;
  };
  // Bottom face on the inner layer, counter-clockwise seen from outside: top is outwards.
  for (int layer = 0; layer < layers; ++layer)
    for (const FaceCell& cell : cells) {
      HexNodes hex;
      for (int c = 0; c < 4; ++c) {
        hex[c] = node(cell.corners[c], layer);
        hex[c + 4] = node(cell.corners[c], layer + 1);
      }
      mesh.element.push_back(hex);
    }
  return mesh;
}

}  // namespace hvi::geometry
