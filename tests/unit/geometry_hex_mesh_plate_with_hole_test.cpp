// Plate with a hole (thesis 4.4.2): radial lines through the corners, the first ring one spacing
// deep, element depths growing outwards, the hole's nodes on the circle, volume of the plate less
// the inscribed polygon of the hole.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <numbers>

#include "geometry_hex_mesh_checks.hpp"
#include "hvi/core/error.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace {

using hvi::geometry::Vec3;
constexpr double kPi = std::numbers::pi;

hvi::deck::Shape plate(double w, double h, double t, double hole) {
  hvi::deck::Shape s;
  s.kind = hvi::deck::ShapeKind::PlateWithHole;
  s.size = {w, h};
  s.thickness = t;
  s.hole_radius = hole;
  s.center = {0.0, 0.0, 0.01};
  s.axis = {0.0, 1.0, 0.0};
  return s;
}

// Nodes of the plate's bottom face in plane coordinates, grouped by radial line (sorted outwards).
using Line = std::vector<std::array<double, 2>>;
std::vector<Line> radial_lines(const hvi::deck::Shape& p, const hvi::geometry::HexMesh& mesh) {
  const auto frame = hvi::geometry::make_axis_frame(p.center, p.axis);
  std::map<std::pair<long, long>, Line> by_direction;  // unit direction rounded to 1e-9
  for (const Vec3& x : mesh.node) {
    const auto local = frame.to_local(x);
    if (std::abs(local[2] + 0.5 * p.thickness) > 1e-12) continue;
    const double rho = std::hypot(local[0], local[1]);
    by_direction[{std::lround(local[0] / rho * 1e9), std::lround(local[1] / rho * 1e9)}].push_back({local[0], local[1]});
  }
  std::vector<Line> lines;
  for (auto& [direction, line] : by_direction) {
    std::sort(line.begin(), line.end(), [](auto& a, auto& b) { return std::hypot(a[0], a[1]) < std::hypot(b[0], b[1]); });
    lines.push_back(line);
  }
  return lines;
}

double distance_to_plate_surface(const hvi::deck::Shape& p, const Vec3& x) {
  const auto local = hvi::geometry::make_axis_frame(p.center, p.axis).to_local(x);
  return std::min({std::abs(std::abs(local[0]) - 0.5 * p.size[0]), std::abs(std::abs(local[1]) - 0.5 * p.size[1]),
                   std::abs(std::abs(local[2]) - 0.5 * p.thickness),
                   std::abs(std::hypot(local[0], local[1]) - p.hole_radius)});
}

TEST(HexMeshPlateWithHole, BiasMeshOfThesis442) {
  const double s = 1e-3;
  const auto p = plate(0.1, 0.08, 0.01, 0.01);
  const auto mesh = hvi::geometry::mesh_plate_with_hole(p, s);
  const auto q = hvi::test::expect_sound_mesh(
      mesh, 1e-3 * s, [&](const Vec3& x) { return distance_to_plate_surface(p, x); }, 1e-12);

  const auto lines = radial_lines(p, mesh);
  const std::size_t radial = lines.front().size() - 1;
  // Shortest line 30 mm: log(1 + 30 x 0.1) / log(1.1) = 14.5 -> 15 elements with bias 1.1.
  EXPECT_EQ(radial, 15u);
  double largest_first = 0, smallest_first = 1, largest_last = 0;
  for (const Line& line : lines) {
    ASSERT_EQ(line.size(), radial + 1);
    EXPECT_NEAR(std::hypot(line[0][0], line[0][1]), 0.01, 1e-15) << "hole node off the circle";
    double previous = 0.0;
    for (std::size_t j = 1; j < line.size(); ++j) {
      const double depth = std::hypot(line[j][0] - line[j - 1][0], line[j][1] - line[j - 1][1]);
      EXPECT_GT(depth, previous) << "element depths must grow outwards";
      previous = depth;
    }
    const double first = std::hypot(line[1][0] - line[0][0], line[1][1] - line[0][1]);
    smallest_first = std::min(smallest_first, first);
    largest_first = std::max(largest_first, first);
    largest_last = std::max(largest_last, previous);
    const auto& end = line.back();
    EXPECT_NEAR(std::min(std::abs(std::abs(end[0]) - 0.05), std::abs(std::abs(end[1]) - 0.04)), 0.0, 1e-15);
  }
  EXPECT_NEAR(smallest_first, s, 0.1 * s);
  EXPECT_NEAR(largest_first, s, 0.1 * s);
  EXPECT_GT(largest_last, 3.0 * s);  // outer elements several times the first
  // A radial line ends on each corner.
  for (const double sx : {-1.0, 1.0})
    for (const double sy : {-1.0, 1.0}) {
      const bool hit = std::any_of(lines.begin(), lines.end(), [&](const Line& l) {
        return std::abs(l.back()[0] - sx * 0.05) < 1e-15 && std::abs(l.back()[1] - sy * 0.04) < 1e-15;
      });
      EXPECT_TRUE(hit) << "no radial line to corner (" << sx << ", " << sy << ")";
    }
  // Volume: the plate less the hole polygon, whose vertices are the hole nodes.
  std::vector<double> angles;
  for (const Line& line : lines) angles.push_back(std::atan2(line[0][1], line[0][0]));
  std::sort(angles.begin(), angles.end());
  double polygon = 0.0;
  for (std::size_t i = 0; i < angles.size(); ++i) {
    const double next = i + 1 < angles.size() ? angles[i + 1] : angles[0] + 2 * kPi;
    polygon += 0.5 * 0.01 * 0.01 * std::sin(next - angles[i]);
  }
  EXPECT_NEAR(q.volume, (0.1 * 0.08 - polygon) * 0.01, 1e-12 * q.volume);
  const double exact = (0.1 * 0.08 - kPi * 0.01 * 0.01) * 0.01;
  EXPECT_LT(std::abs(q.volume / exact - 1.0), 1e-3);
  // Through the thickness: round(t / s) = 10 layers.
  EXPECT_EQ(q.elements, lines.size() * radial * 10u);
}

TEST(HexMeshPlateWithHole, NodeSetsHoleAndOuterEdge) {
  const auto p = plate(0.05, 0.05, 0.004, 0.005);
  const auto mesh = hvi::geometry::mesh_plate_with_hole(p, 1e-3);
  const auto frame = hvi::geometry::make_axis_frame(p.center, p.axis);
  ASSERT_TRUE(mesh.node_sets.count("hole") && mesh.node_sets.count("outer_edge"));
  for (auto n : mesh.node_sets.at("hole")) {
    const auto local = frame.to_local(mesh.node[n]);
    EXPECT_NEAR(std::hypot(local[0], local[1]), 0.005, 1e-15);
  }
  for (auto n : mesh.node_sets.at("outer_edge")) {
    const auto local = frame.to_local(mesh.node[n]);
    EXPECT_NEAR(std::max(std::abs(local[0]), std::abs(local[1])), 0.025, 1e-15);
  }
  // 4 layers: 5 levels of the ring of lines.
  EXPECT_EQ(mesh.node_sets.at("hole").size() % 5, 0u);
  EXPECT_EQ(mesh.node_sets.at("hole").size(), mesh.node_sets.at("outer_edge").size());
}

TEST(HexMeshPlateWithHole, GivenCountsOverrideTheBias) {
  auto p = plate(0.05, 0.05, 0.004, 0.005);
  p.radial_elements = 6;
  p.layers = 2;
  const auto mesh = hvi::geometry::mesh_plate_with_hole(p, 1e-3);
  const auto lines = radial_lines(p, mesh);
  EXPECT_EQ(lines.front().size(), 7u);
  EXPECT_EQ(mesh.element.size(), lines.size() * 6u * 2u);
}

TEST(HexMeshPlateWithHole, ThesisPlateOfApplicationII) {
  // 250 x 250 x 25 mm (VALIDATION.md), hole of 15 mm radius filled with 1 mm SPH particles.
  const auto p = plate(0.25, 0.25, 0.025, 0.015);
  const auto mesh = hvi::geometry::mesh_plate_with_hole(p, 1e-3);
  const auto q = measure_hex_mesh(mesh);
  EXPECT_GT(q.min_jacobian, 0.0);
  // 96 lines x 26 rings x 25 layers: about the 60,000 elements of the thesis's hybrid target.
  EXPECT_EQ(q.elements, 96u * 26u * 25u);
  EXPECT_NEAR(q.min_edge, 1e-3 * 0.98, 0.1e-3);
  EXPECT_GT(q.max_edge, 10e-3);
}

TEST(HexMeshPlateWithHole, TooManyRadialElementsIsAnInputError) {
  auto p = plate(0.05, 0.05, 0.004, 0.005);
  p.radial_elements = 25;  // 25 x 1 mm do not fit in the 20 mm ligament
  EXPECT_THROW(hvi::geometry::mesh_plate_with_hole(p, 1e-3), hvi::InputError);
  p.radial_elements.reset();
  p.hole_radius = 0.03;
  EXPECT_THROW(hvi::geometry::mesh_plate_with_hole(p, 1e-3), hvi::InputError);
}

}  // namespace
