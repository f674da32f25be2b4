// A perforated plate (thesis chapter 9): holes on a square pattern. The FE mesh is one
// plate_with_hole tile per cell, merged into one conforming mesh (no interior boundary, no
// duplicate nodes, every boundary node on the plate's surface, the volume of the tiles); the SPH
// particles fill the plate outside the holes with the exact volume.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace {

using hvi::geometry::Vec3;

hvi::deck::Shape perforated(double pitch, double thickness, double hole) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::PerforatedPlate;
  s.holes = {3, 2};
  s.pitch = pitch;
  s.size = {3 * pitch, 2 * pitch};
  s.thickness = thickness;
  s.hole_radius = hole;
  s.center = {0.01, 0.0, -0.002};
  s.axis = {0.0, 0.6, 0.8};
  s.bias = 1.15;
  return s;
}

// Distance to the nearest surface of the plate: its faces and its holes' cylinders.
double distance_to_surface(const hvi::deck::Shape& p, const Vec3& x) {
  const Vec3 local = hvi::geometry::make_axis_frame(p.center, p.axis).to_local(x);
  double d = std::min({std::abs(std::abs(local[0]) - 0.5 * p.size[0]), std::abs(std::abs(local[1]) - 0.5 * p.size[1]),
                       std::abs(std::abs(local[2]) - 0.5 * p.thickness)});
  for (int i = 0; i < p.holes[0]; ++i)
    for (int j = 0; j < p.holes[1]; ++j) {
      const double cx = -0.5 * p.size[0] + (i + 0.5) * p.pitch, cy = -0.5 * p.size[1] + (j + 0.5) * p.pitch;
      d = std::min(d, std::abs(std::hypot(local[0] - cx, local[1] - cy) - p.hole_radius));
    }
  return d;
}

TEST(GeometryPerforatedPlate, TilesMergeIntoOneConformingMesh) {
  const double s = 1e-3;
  const auto p = perforated(0.02, 0.004, 0.005);
  const hvi::geometry::HexMesh mesh = hvi::geometry::mesh_perforated_plate(p, s);
  const auto quality = hvi::test::expect_sound_mesh(
      mesh, 1e-6 * p.pitch, [&](const Vec3& x) { return distance_to_surface(p, x); }, 1e-12);
  // The tiles' volume: six times one tile's.
  hvi::deck::Shape tile = p;
  tile.kind = hvi::deck::ShapeKind::PlateWithHole;
  tile.size = {p.pitch, p.pitch};
  const hvi::geometry::HexMesh one = hvi::geometry::mesh_plate_with_hole(tile, s);
  EXPECT_NEAR(quality.volume, 6 * hvi::geometry::measure_hex_mesh(one).volume, 1e-12 * quality.volume);
  EXPECT_EQ(quality.elements, 6 * one.element.size());
  EXPECT_EQ(mesh.node_sets.at("hole").size(), 6 * one.node_sets.at("hole").size());
  for (const auto n : mesh.node_sets.at("outer_edge")) {
    const Vec3 local = hvi::geometry::make_axis_frame(p.center, p.axis).to_local(mesh.node[n]);
    EXPECT_NEAR(std::max(std::abs(local[0]) / (0.5 * p.size[0]), std::abs(local[1]) / (0.5 * p.size[1])), 1.0, 1e-9);
  }
}

TEST(GeometryPerforatedPlate, ParticlesFillThePlateOutsideTheHoles) {
  hvi::deck::Body body;
  body.name = "plate";
  body.spacing = 1e-3;
  body.shape = perforated(0.02, 0.004, 0.005);
  const hvi::geometry::ParticleCloud cloud = hvi::geometry::generate_particles(body);
  const double exact = (0.06 * 0.04 - 6 * std::numbers::pi * 25e-6) * 0.004;
  EXPECT_NEAR(hvi::geometry::shape_volume(body.shape), exact, 1e-15);
  double volume = 0.0;
  for (const double v : cloud.volume) volume += v;
  EXPECT_NEAR(volume, exact, 1e-12 * exact);
  // 60 x 40 x 4 cells, less the lattice points in the holes (about 6 pi 25 x 4).
  EXPECT_NEAR(static_cast<double>(cloud.position.size()), 9600 - 6 * std::numbers::pi * 25 * 4, 60);
  for (const Vec3& x : cloud.position) EXPECT_TRUE(hvi::geometry::shape_contains(body.shape, x));
}

}  // namespace
