// Revolved meshes: rods with conical and rounded noses and a double cone, tips included.
// The mesh volume differs from the exact solid of the piecewise-linear profile by the polygonal
// section (chords on the circle) and by the minimum radius at the tips.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace {

using hvi::geometry::Vec3;

hvi::deck::Shape revolved(std::vector<std::array<double, 2>> profile) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::Revolved;
  s.profile = std::move(profile);
  s.base = {0.0, 0.01, 0.0};
  s.axis = {1.0, 0.0, 0.0};
  return s;
}

// Rod of radius 5 mm, 20 mm long, then a cone to a point 8 mm further.
hvi::deck::Shape conical_rod() { return revolved({{0.0, 0.005}, {0.02, 0.005}, {0.028, 0.0}}); }

// Rod of radius 5 mm with a hemispherical nose given by 9 profile points.
hvi::deck::Shape rounded_rod() {
  std::vector<std::array<double, 2>> profile{{0.0, 0.005}, {0.02, 0.005}};
  for (int i = 1; i <= 8; ++i) {
    const double angle = 0.5 * std::numbers::pi * i / 8;
    profile.push_back({0.02 + 0.005 * std::sin(angle), 0.005 * std::cos(angle)});
  }
  return revolved(profile);
}

// The mesh's intended radius at z: the profile's, held at the minimum radius.
double mesh_radius(const hvi::deck::Shape& s, double spacing, double z) {
  double widest = 0.0, r = 0.0;
  for (const auto& p : s.profile) widest = std::max(widest, p[1]);
  for (std::size_t i = 0; i + 1 < s.profile.size(); ++i) {
    const auto& a = s.profile[i];
    const auto& b = s.profile[i + 1];
    if (z >= a[0] - 1e-15 && z <= b[0] + 1e-15) r = a[1] + (b[1] - a[1]) * (z - a[0]) / (b[0] - a[0]);
  }
  return std::max(r, hvi::geometry::kRevolvedMinRadiusFraction * std::min(spacing, widest));
}

struct Measured {
  hvi::geometry::HexMeshQuality quality;
  double error;  // relative to the exact volume of the profile's solid
};

Measured measure_revolved(const hvi::deck::Shape& s, double spacing) {
  const auto frame = hvi::geometry::make_axis_frame(s.base, s.axis);
  const auto mesh = hvi::geometry::mesh_revolved(s, spacing);
  const double z0 = s.profile.front()[0], z1 = s.profile.back()[0];
  // Boundary nodes: on an end face, or (the lateral nodes on the circle of the section) at the
  // mesh radius of their z.
  const auto q = hvi::test::expect_sound_mesh(
      mesh, 1e-3 * spacing * hvi::geometry::kRevolvedMinRadiusFraction,
      [&](const Vec3& x) {
        const auto local = frame.to_local(x);
        const double rho = std::hypot(local[0], local[1]);
        return std::min({std::abs(local[2] - z0), std::abs(local[2] - z1), std::abs(rho - mesh_radius(s, spacing, local[2]))});
      },
      1e-12);
  return {q, q.volume / hvi::geometry::shape_volume(s) - 1.0};
}

TEST(HexMeshRevolved, ConicalNoseEndsInASmallFlatTip) {
  const double s = 0.5e-3;
  const auto m = measure_revolved(conical_rod(), s);
  // Section: 16 core cells per side, 5 radial; slabs: 40 on the rod, 16 on the cone.
  EXPECT_EQ(m.quality.elements, (16u * 16u + 4u * 16u * 5u) * 56u);
  EXPECT_LT(std::abs(m.error), 0.005);
  EXPECT_GT(m.quality.min_jacobian, 0.0);
}

TEST(HexMeshRevolved, RoundedNoseFollowsEveryProfilePoint) {
  const double s = 0.5e-3;
  const auto m = measure_revolved(rounded_rod(), s);
  EXPECT_LT(std::abs(m.error), 0.005);
  EXPECT_GT(m.quality.min_scaled_jacobian, 0.0);
}

TEST(HexMeshRevolved, VolumeConvergesWhenSpacingHalves) {
  for (const auto& shape : {conical_rod(), revolved({{0.0, 0.0}, {0.01, 0.005}, {0.02, 0.0}})}) {
    const double coarse = measure_revolved(shape, 1e-3).error, fine = measure_revolved(shape, 0.5e-3).error;
    EXPECT_LT(std::abs(fine), 0.35 * std::abs(coarse));
  }
}

}  // namespace
