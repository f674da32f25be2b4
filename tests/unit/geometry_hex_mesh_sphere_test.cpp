// Cubed-sphere meshes: every boundary node on the sphere, volume within the error of the bilinear
// surface facets, converging as the spacing halves.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace {

using hvi::geometry::Vec3;

hvi::deck::Shape sphere(double radius) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::Sphere;
  s.radius = radius;
  s.center = {0.05, -0.02, 0.01};
  return s;
}

struct Measured {
  hvi::geometry::HexMeshQuality quality;
  double error;
};

Measured measure_sphere(const hvi::deck::Shape& s, double spacing) {
  const auto mesh = hvi::geometry::mesh_sphere(s, spacing);
  const auto q = hvi::test::expect_sound_mesh(
      mesh, 1e-3 * spacing,
      [&](const Vec3& x) {
        return std::hypot(x[0] - s.center[0], x[1] - s.center[1], x[2] - s.center[2]) - s.radius;
      },
      1e-12 * s.radius);
  return {q, q.volume / (4.0 / 3.0 * std::numbers::pi * std::pow(s.radius, 3)) - 1.0};
}

TEST(HexMeshSphere, CubedSphereWithinHalfAPercent) {
  const double s = 1e-3;
  const auto m = measure_sphere(sphere(0.01), s);
  // Core 16^3 (round(pi R / 2s)), 6 faces x 16^2 x 6 layers (round(0.6 R / s)).
  EXPECT_EQ(m.quality.elements, 16u * 16u * 16u + 6u * 16u * 16u * 6u);
  EXPECT_LT(std::abs(m.error), 0.005);  // measured -0.42 %
  EXPECT_GT(m.quality.min_edge, 0.3 * s);
  EXPECT_GT(m.quality.min_scaled_jacobian, 0.3);
}

TEST(HexMeshSphere, VolumeErrorFallsWhenSpacingHalves) {
  const auto coarse = measure_sphere(sphere(0.01), 2e-3).error;
  const auto fine = measure_sphere(sphere(0.01), 1e-3).error;
  EXPECT_LT(std::abs(fine), 0.3 * std::abs(coarse));  // measured -1.67 % -> -0.42 %
}

TEST(HexMeshSphere, SmallSphereIsOneCubeAndSixBlocks) {
  const auto m = measure_sphere(sphere(0.5e-3), 1e-3);
  EXPECT_EQ(m.quality.elements, 7u);
}

}  // namespace
