// Plate with a central hole (thesis 4.4.2, Fig. 4.10). In the plate's plane: straight radial lines
// from the hole to the plate's edges at about equal angles, with a line to each of the four
// corners; along every line the first element is `spacing` deep (the SPH spacing of the particles
// that fill the hole) and each further one `ratio` times the previous, the ratio solved per line so
// the line ends on the edge. The plane mesh is extruded through the thickness.
#include <algorithm>
#include <cmath>
#include <numbers>
#include <sstream>

#include "hex_mesh_sections.hpp"
#include "hvi/core/error.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

namespace {


// Elements per radial line: given, or as many as a geometric series with the deck's bias needs to
// cover the shortest line, but never so many that elements would shrink outwards on it.
int radial_element_count(const deck::Shape& plate, double shortest, double spacing) {
  if (plate.radial_elements) return *plate.radial_elements;
  const int most = std::max(1, static_cast<int>(std::floor(shortest / spacing)));
  const double wanted = plate.bias > 1.0 ? std::log1p(shortest * (plate.bias - 1.0) / spacing) / std::log(plate.bias)
                                         : shortest / spacing;
  return std::clamp(static_cast<int>(std::lround(wanted)), 1, most);
}

std::vector<NodeIndex> nodes_of_points(const detail::QuadSection& section, std::vector<NodeIndex> points, int layers) {
  std::vector<NodeIndex> nodes;
  for (int level = 0; level <= layers; ++level)
    for (NodeIndex p : points) nodes.push_back(detail::extruded_node(section, p, level));
  std::sort(nodes.begin(), nodes.end());
  return nodes;
}

}  // namespace

HexMesh mesh_plate_with_hole(const deck::Shape& plate, double spacing) {
  const double hx = 0.5 * plate.size[0], hy = 0.5 * plate.size[1], r = plate.hole_radius;
  if (!(r > 0.0) || !(r < std::min(hx, hy)))
    throw InputError(plate.where, "shape.hole_radius", "must be > 0 and smaller than half the plate's smaller side");
  const double shortest = std::min(hx, hy) - r;
  const int radial = radial_element_count(plate, shortest, spacing);
  if (radial * spacing > shortest * (1.0 + 1e-12))
  {
    std::ostringstream message;
    message << radial << " elements of at least the spacing (" << spacing
            << " m) do not fit between the hole and the nearest edge (" << shortest << " m)";
    throw InputError(plate.where, "shape.radial_elements", message.str());
  }

  // The four sectors between corner lines, counter-clockwise from the corner at (+hx, -hy); each
  // gets about `spacing` of hole circumference per line.
  const double corner_angle = std::atan2(hy, hx);
  const double sector_start[4] = {-corner_angle, corner_angle, std::numbers::pi - corner_angle, std::numbers::pi + corner_angle};
  const double sector_span[4] = {2 * corner_angle, std::numbers::pi - 2 * corner_angle, 2 * corner_angle, std::numbers::pi - 2 * corner_angle};
  const Vec3 corner[4] = {{hx, -hy, 0}, {hx, hy, 0}, {-hx, hy, 0}, {-hx, -hy, 0}};
  struct Line {
    detail::Vec2 hole, edge;
  };
  std::vector<Line> lines;
  for (int sector = 0; sector < 4; ++sector) {
    const int count = detail::cells_along(sector_span[sector] * r, spacing);
    for (int m = 0; m < count; ++m) {
      const double angle = sector_start[sector] + sector_span[sector] * m / count;
      const double c = std::cos(angle), s = std::sin(angle);
      // The corner line ends on the corner exactly; the others on the sector's edge.
      const double reach = m == 0 ? std::hypot(hx, hy) : (sector % 2 == 0 ? hx / std::abs(c) : hy / std::abs(s));
      lines.push_back({{r * c, r * s}, m == 0 ? detail::Vec2{corner[sector][0], corner[sector][1]}
                                              : detail::Vec2{reach * c, reach * s}});
    }
  }

  // Node (m, j) is point j along line m, j = 0 on the hole; quads go outwards, then
  // counter-clockwise.
  detail::QuadSection section;
  const int around = static_cast<int>(lines.size());
  for (const Line& line : lines) {
    const double dx = line.edge[0] - line.hole[0], dy = line.edge[1] - line.hole[1];
    const double length = std::hypot(dx, dy);
    const double ratio = radial == 1 ? 1.0 : detail::growth_ratio(length, spacing, radial);
    double along = 0.0, size = radial == 1 ? length : spacing;
    for (int j = 0; j <= radial; ++j) {
      const double t = j == radial ? 1.0 : along / length;
      section.point.push_back({line.hole[0] + t * dx, line.hole[1] + t * dy});
      along += size;
      size *= ratio;
    }
  }
  const auto point = [&](int m, int j) { return static_cast<NodeIndex>((m % around) * (radial + 1) + j); };
  for (int m = 0; m < around; ++m)
    for (int j = 0; j < radial; ++j) section.quad.push_back({point(m, j), point(m, j + 1), point(m + 1, j + 1), point(m + 1, j)});

  const int layers = plate.layers.value_or(detail::cells_along(plate.thickness, spacing));
  const AxisFrame frame = make_axis_frame(plate.center, plate.axis);
  HexMesh mesh = detail::extrude_section(section, layers, [&](const detail::Vec2& p, int level) {
    return frame.to_world({p[0], p[1], plate.thickness * (static_cast<double>(level) / layers - 0.5)});
  });
  std::vector<NodeIndex> hole, edge;
  for (int m = 0; m < around; ++m) {
    hole.push_back(point(m, 0));
    edge.push_back(point(m, radial));
  }
  mesh.node_sets["hole"] = nodes_of_points(section, hole, layers);
  mesh.node_sets["outer_edge"] = nodes_of_points(section, edge, layers);
  return mesh;
}

}  // namespace hvi::geometry
