// Box meshes: exact volume, identical cubes, nodes on the faces.
#include <gtest/gtest.h>

#include <algorithm>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace {

using hvi::geometry::Vec3;

hvi::deck::Shape box(Vec3 min, Vec3 max) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::Box;
  s.min = min;
  s.max = max;
  return s;
}

// Distance to the nearest face of the box [min, max].
double distance_to_faces(const hvi::deck::Shape& b, const Vec3& x) {
  double d = 1e300;
  for (int i = 0; i < 3; ++i) d = std::min({d, std::abs(x[i] - b.min[i]), std::abs(x[i] - b.max[i])});
  return d;
}

TEST(HexMeshBox, CubesOfTheSpacingFillTheBoxExactly) {
  const auto b = box({-0.5, 0.0, 1.0}, {0.5, 0.5, 1.3});
  const auto mesh = hvi::geometry::mesh_box(b, 0.1);
  const auto q = hvi::test::expect_sound_mesh(
      mesh, 1e-6, [&](const Vec3& x) { return distance_to_faces(b, x); }, 1e-14);
  EXPECT_EQ(q.elements, 10u * 5u * 3u);
  EXPECT_EQ(q.nodes, 11u * 6u * 4u);
  EXPECT_NEAR(q.volume, 1.0 * 0.5 * 0.3, 1e-15);
  // Every corner of a cube of edge 0.1: det J = (0.1 / 2)^3.
  EXPECT_NEAR(q.min_jacobian, 1.25e-4, 1e-15);
  EXPECT_NEAR(q.max_jacobian, 1.25e-4, 1e-15);
  EXPECT_NEAR(q.min_scaled_jacobian, 1.0, 1e-12);
}

TEST(HexMeshBox, EdgeCountsRoundAndNeverVanish) {
  // 0.25 / 0.1 rounds to 3 cells (0.0833 each); 0.01 is thinner than the spacing: one cell.
  const auto mesh = hvi::geometry::mesh_box(box({0, 0, 0}, {0.25, 1.0, 0.01}), 0.1);
  const auto q = measure_hex_mesh(mesh);
  EXPECT_EQ(q.elements, 3u * 10u * 1u);
  EXPECT_NEAR(q.volume, 0.25 * 0.01, 1e-16);
  EXPECT_NEAR(q.min_edge, 0.01, 1e-15);
  EXPECT_NEAR(q.max_edge, 0.1, 1e-15);
}

}  // namespace
