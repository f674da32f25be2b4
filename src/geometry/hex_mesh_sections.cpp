// Planar sections and their extrusion (hex_mesh_sections.hpp).
#include "hex_mesh_sections.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hvi::geometry::detail {

int cells_along(double length, double spacing) {
  return std::max(1, static_cast<int>(std::lround(length / spacing)));
}

QuadSection rectangle_section(const std::vector<double>& x, const std::vector<double>& y) {
  const int nx = static_cast<int>(x.size()) - 1, ny = static_cast<int>(y.size()) - 1;
  QuadSection s;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) s.point.push_back({x[i], y[j]});
  const auto at = [nx](int i, int j) { return static_cast<NodeIndex>(j * (nx + 1) + i); };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) s.quad.push_back({at(i, j), at(i + 1, j), at(i + 1, j + 1), at(i, j + 1)});
  return s;
}

std::vector<double> uniform_coordinates(double lo, double hi, int n) {
  std::vector<double> x(static_cast<std::size_t>(n) + 1);
  for (int i = 0; i <= n; ++i) x[i] = lo + (hi - lo) * i / n;
  return x;
}

double growth_ratio(double length, double first, int count) {
  const auto covered = [&](double q) {
    double sum = 0.0, size = first;
    for (int i = 0; i < count; ++i, size *= q) sum += size;
    return sum;
  };
  double lo = 1.0, hi = 2.0;
  while (covered(hi) < length) hi *= 2.0;
  for (int iteration = 0; iteration < 200 && hi - lo > 1e-15 * hi; ++iteration) {
    const double mid = 0.5 * (lo + hi);
    (covered(mid) < length ? lo : hi) = mid;
  }
  return 0.5 * (lo + hi);
}

DiskDivision disk_division(double radius, double spacing) {
  // A quarter of the circle per core side; the radial blocks span the gap at the sides' middles.
  return {cells_along(0.5 * std::numbers::pi * radius, spacing), cells_along((1.0 - kDiskCoreFraction) * radius, spacing)};
}

QuadSection disk_section(double radius, const DiskDivision& division) {
  const int n = division.core;
  const int layers = division.radial;
  const double half = kDiskCoreFraction * radius;
  QuadSection s;
  // Core lattice (i, j), 0 <= i, j <= n.
  const auto core = [n](int i, int j) { return static_cast<NodeIndex>(j * (n + 1) + i); };
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) s.point.push_back({half * (2.0 * i / n - 1), half * (2.0 * j / n - 1)});
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) s.quad.push_back({core(i, j), core(i + 1, j), core(i + 1, j + 1), core(i, j + 1)});

  // The core's boundary, counter-clockwise from the corner at -45 degrees: point k sits at angle
  // -pi/4 + k pi / (2n) on the circle.
  const int around = 4 * n;
  std::vector<NodeIndex> ring(around);
  for (int k = 0; k < n; ++k) {
    ring[k] = core(n, k);              // right side, upwards
    ring[n + k] = core(n - k, n);      // top, leftwards
    ring[2 * n + k] = core(0, n - k);  // left, downwards
    ring[3 * n + k] = core(k, 0);      // bottom, rightwards
  }
  // Shell nodes on layers 1..layers, blended along straight lines from the square to the circle.
  const NodeIndex shell = static_cast<NodeIndex>(s.point.size());
  const auto node = [&](int k, int layer) {
    k %= around;
    return layer == 0 ? ring[k] : shell + static_cast<NodeIndex>((layer - 1) * around + k);
  };
  for (int layer = 1; layer <= layers; ++layer)
    for (int k = 0; k < around; ++k) {
      const Vec2 inner = s.point[ring[k]];
      const double angle = -0.25 * std::numbers::pi + k * std::numbers::pi / (2.0 * n);
      const Vec2 outer = {radius * std::cos(angle), radius * std::sin(angle)};
      const double t = static_cast<double>(layer) / layers;
      s.point.push_back({inner[0] + t * (outer[0] - inner[0]), inner[1] + t * (outer[1] - inner[1])});
    }
  // Outwards first, then counter-clockwise: e_r x e_theta = +z.
  for (int layer = 0; layer < layers; ++layer)
    for (int k = 0; k < around; ++k)
      s.quad.push_back({node(k, layer), node(k, layer + 1), node(k + 1, layer + 1), node(k + 1, layer)});
  return s;
}

QuadSection annulus_section(double inner, double outer, int around, int radial) {
  QuadSection s;
  for (int j = 0; j <= radial; ++j) {
    const double r = inner + (outer - inner) * j / radial;
    for (int k = 0; k < around; ++k) {
      const double angle = 2.0 * std::numbers::pi * k / around;
      s.point.push_back({r * std::cos(angle), r * std::sin(angle)});
    }
  }
  const auto node = [around](int k, int j) { return static_cast<NodeIndex>(j * around + k % around); };
  for (int j = 0; j < radial; ++j)
    for (int k = 0; k < around; ++k) s.quad.push_back({node(k, j), node(k, j + 1), node(k + 1, j + 1), node(k + 1, j)});
  return s;
}

HexMesh extrude_section(const QuadSection& section, int layers,
                        const std::function<Vec3(const Vec2& point, int level)>& place) {
  HexMesh mesh;
  mesh.node.reserve(section.point.size() * (layers + 1));
  for (int level = 0; level <= layers; ++level)
    for (const Vec2& p : section.point) mesh.node.push_back(place(p, level));
  mesh.element.reserve(section.quad.size() * layers);
  for (int level = 0; level < layers; ++level)
    for (const auto& q : section.quad) {
      HexNodes hex;
      for (int c = 0; c < 4; ++c) {
        hex[c] = extruded_node(section, q[c], level);
        hex[c + 4] = extruded_node(section, q[c], level + 1);
      }
      mesh.element.push_back(hex);
    }
  return mesh;
}

}  // namespace hvi::geometry::detail
