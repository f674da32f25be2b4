#pragma once
// Checks every hex mesh test applies: positive corner Jacobians, a conforming closed surface, no
// duplicated or unused nodes, boundary nodes on the shape's surface.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <set>
#include <unordered_map>

#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::test {

// Pairs of distinct nodes closer than `tolerance` (found through a grid of `tolerance` cells).
inline std::size_t coincident_node_pairs(const geometry::HexMesh& mesh, double tolerance) {
  std::unordered_map<std::int64_t, std::vector<std::size_t>> cells;
  const auto cell_of = [&](const geometry::Vec3& x, int d) { return std::int64_t(std::floor(x[d] / tolerance)); };
  const auto key = [](std::int64_t i, std::int64_t j, std::int64_t k) {
    return (i * 73856093) ^ (j * 19349663) ^ (k * 83492791);
  };
  std::size_t pairs = 0;
  for (std::size_t n = 0; n < mesh.node.size(); ++n) {
    const auto& x = mesh.node[n];
    const std::int64_t i = cell_of(x, 0), j = cell_of(x, 1), k = cell_of(x, 2);
    for (int di = -1; di <= 1; ++di)
      for (int dj = -1; dj <= 1; ++dj)
        for (int dk = -1; dk <= 1; ++dk) {
          const auto found = cells.find(key(i + di, j + dj, k + dk));
          if (found == cells.end()) continue;
          for (std::size_t m : found->second) {
            const auto& y = mesh.node[m];
            if (std::hypot(x[0] - y[0], x[1] - y[1], x[2] - y[2]) < tolerance) ++pairs;
          }
        }
    cells[key(i, j, k)].push_back(n);
  }
  return pairs;
}

// The nodes of the boundary faces.
inline std::set<geometry::NodeIndex> boundary_nodes(const geometry::FaceCensus& census) {
  std::set<geometry::NodeIndex> nodes;
  for (const auto& face : census.boundary) nodes.insert(face.begin(), face.end());
  return nodes;
}

// Positive Jacobians, conforming faces, every node used, no two nodes within `merge_tolerance`;
// `distance_to_surface` must vanish (below `surface_tolerance`) at every boundary node.
inline geometry::HexMeshQuality expect_sound_mesh(const geometry::HexMesh& mesh, double merge_tolerance,
                                                  const std::function<double(const geometry::Vec3&)>& distance_to_surface,
                                                  double surface_tolerance) {
  const geometry::HexMeshQuality quality = measure_hex_mesh(mesh);
  EXPECT_GT(quality.elements, 0u);
  EXPECT_GT(quality.min_jacobian, 0.0);
  EXPECT_GT(quality.min_scaled_jacobian, 0.0);
  const geometry::FaceCensus census = census_faces(mesh);
  EXPECT_EQ(census.overused, 0u);
  EXPECT_EQ(census.interior * 2 + census.boundary.size(), 6 * mesh.element.size());
  std::vector<bool> used(mesh.node.size(), false);
  for (const auto& hex : mesh.element)
    for (auto n : hex) used[static_cast<std::size_t>(n)] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0) << "nodes no element uses";
  EXPECT_EQ(coincident_node_pairs(mesh, merge_tolerance), 0u) << "duplicated nodes";
  // A closed surface: the outward vector areas of the boundary faces (1/2 d02 x d13 for a bilinear
  // quad) add up to zero.
  geometry::Vec3 area{0, 0, 0};
  double total_area = 0.0;
  for (const auto& f : census.boundary) {
    const auto& a = mesh.node[f[0]];
    const auto& b = mesh.node[f[1]];
    const auto& c = mesh.node[f[2]];
    const auto& d = mesh.node[f[3]];
    const geometry::Vec3 p{c[0] - a[0], c[1] - a[1], c[2] - a[2]}, q{d[0] - b[0], d[1] - b[1], d[2] - b[2]};
    const geometry::Vec3 n{0.5 * (p[1] * q[2] - p[2] * q[1]), 0.5 * (p[2] * q[0] - p[0] * q[2]),
                           0.5 * (p[0] * q[1] - p[1] * q[0])};
    for (int i = 0; i < 3; ++i) area[i] += n[i];
    total_area += std::hypot(n[0], n[1], n[2]);
  }
  EXPECT_LT(std::hypot(area[0], area[1], area[2]), 1e-12 * total_area) << "the boundary is not closed";
  double worst = 0.0;
  for (auto n : boundary_nodes(census)) worst = std::max(worst, std::abs(distance_to_surface(mesh.node[n])));
  EXPECT_LT(worst, surface_tolerance) << "a boundary node off the surface";
  return quality;
}

}  // namespace hvi::test
