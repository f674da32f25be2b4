// Cylinder (O-grid) and tube meshes. Their sections are polygons with straight chords between
// equiangular nodes on the circles, so the mesh volume is exactly the polygon area times the
// length; the test checks that, and the polygonal error against pi R^2 L and its convergence.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace {

using hvi::geometry::Vec3;
constexpr double kPi = std::numbers::pi;

hvi::deck::Shape cylinder(double radius, double length, double inner_radius = 0.0) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::Cylinder;
  s.radius = radius;
  s.length = length;
  s.inner_radius = inner_radius;
  s.base = {0.1, -0.2, 0.3};
  const double n = 1.0 / std::sqrt(3.0);
  s.axis = {n, n, n};  // oblique, so the frame is exercised
  return s;
}

// Area of the regular n-gon inscribed in a circle of radius r.
double polygon_area(double r, int n) { return 0.5 * n * r * r * std::sin(2.0 * kPi / n); }

// Distance of x from the closed surface of the cylinder or tube (0 on it).
double distance_to_surface(const hvi::deck::Shape& c, const Vec3& x) {
  const auto local = hvi::geometry::make_axis_frame(c.base, c.axis).to_local(x);
  const double rho = std::hypot(local[0], local[1]);
  double d = std::min({std::abs(local[2]), std::abs(local[2] - c.length), std::abs(rho - c.radius)});
  if (c.inner_radius > 0) d = std::min(d, std::abs(rho - c.inner_radius));
  return d;
}

struct Measured {
  hvi::geometry::HexMeshQuality quality;
  double error;  // relative to the analytic volume
};

Measured measure_cylinder(const hvi::deck::Shape& c, double spacing) {
  const auto mesh = hvi::geometry::mesh_cylinder(c, spacing);
  const auto q = hvi::test::expect_sound_mesh(
      mesh, 1e-3 * spacing, [&](const Vec3& x) { return distance_to_surface(c, x); }, 1e-12 * c.radius);
  const double exact = kPi * (c.radius * c.radius - c.inner_radius * c.inner_radius) * c.length;
  return {q, q.volume / exact - 1.0};
}

TEST(HexMeshCylinder, OGridVolumeIsThePolygonPrism) {
  const auto c = cylinder(0.01, 0.02);
  const double s = 1e-3;
  const auto m = measure_cylinder(c, s);
  // 16 core cells per side (round(pi R / 2s)), 5 radial, 20 axial: 64 chords on the circle.
  EXPECT_EQ(m.quality.elements, (16u * 16u + 4u * 16u * 5u) * 20u);
  EXPECT_NEAR(m.quality.volume, polygon_area(0.01, 64) * 0.02, 1e-12 * m.quality.volume);
  EXPECT_LT(std::abs(m.error), 0.002);  // the 64-gon: -0.161 %
  EXPECT_LT(m.error, 0.0);
}

TEST(HexMeshCylinder, NoCollapsedElementsOnTheAxis) {
  const double s = 1e-3;
  const auto m = measure_cylinder(cylinder(0.01, 0.02), s);
  EXPECT_GT(m.quality.min_edge, 0.3 * s);        // measured 0.59 s (radial edges at the core's corners)
  EXPECT_LT(m.quality.max_edge, 1.3 * s);
  EXPECT_GT(m.quality.min_scaled_jacobian, 0.5);  // no wedge on the axis, no sliver at the corners
}

TEST(HexMeshCylinder, VolumeErrorFallsFourfoldWhenSpacingHalves) {
  const auto c = cylinder(0.01, 0.01);
  const double coarse = measure_cylinder(c, 2e-3).error, fine = measure_cylinder(c, 1e-3).error;
  EXPECT_LT(std::abs(fine), 0.3 * std::abs(coarse));  // chord error ~ (2 pi / N)^2 / 6
}

TEST(HexMeshCylinder, ThinCylinderStillGetsACore) {
  // Radius below the spacing: one core cell and one radial cell per side, still positive.
  const auto m = measure_cylinder(cylinder(0.4e-3, 2e-3), 1e-3);
  EXPECT_EQ(m.quality.elements, 5u * 2u);
}

TEST(HexMeshTube, RadialByCircumferentialByAxial) {
  const auto c = cylinder(0.01, 0.01, 0.006);
  const auto m = measure_cylinder(c, 1e-3);
  // round(pi (R + r) / s) = 50 around, 4 radial, 10 axial.
  EXPECT_EQ(m.quality.elements, 50u * 4u * 10u);
  EXPECT_NEAR(m.quality.volume, (polygon_area(0.01, 50) - polygon_area(0.006, 50)) * 0.01, 1e-12 * m.quality.volume);
  EXPECT_LT(std::abs(m.error), 0.003);  // the 50-gons: -0.263 %
  const double fine = measure_cylinder(c, 0.5e-3).error;
  EXPECT_LT(std::abs(fine), 0.3 * std::abs(m.error));
}

}  // namespace
