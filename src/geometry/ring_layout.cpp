#include "hvi/geometry/ring_layout.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hvi::geometry {

RingLayout solid_ring_layout(double radius, double dx) {
  const long n = std::max(0L, std::lround(radius / dx - 0.5));
  const double cells = (n + 0.5) * (n + 0.5);  // disc area in units of pi dr^2
  RingLayout layout;
  layout.ring_spacing = radius / (n + 0.5);
  const double dr = layout.ring_spacing;
  // The axis particle owns the disc of radius dr/2; ring k owns the annulus [k - 1/2, k + 1/2] dr of
  // area 2 pi k dr^2, shared by its 6k particles. The fractions are exact without dividing by R,
  // so a section of zero radius still gives its one particle the whole slice.
  layout.rings.push_back({0.0, 1, 0.25 / cells, dr});
  for (long k = 1; k <= n; ++k)
    layout.rings.push_back({k * dr, static_cast<int>(6 * k), (1.0 / 3.0) / cells, std::numbers::pi / 3.0 * dr});
  return layout;
}

RingLayout tube_ring_layout(double inner_radius, double outer_radius, double dx) {
  const long n = std::max(1L, std::lround((outer_radius - inner_radius) / dx));
  RingLayout layout;
  layout.ring_spacing = (outer_radius - inner_radius) / n;
  const double dr = layout.ring_spacing;
  const double area = outer_radius * outer_radius - inner_radius * inner_radius;  // over pi
  const long first_count = std::max(3L, std::lround(2.0 * std::numbers::pi * (inner_radius + 0.5 * dr) / dr));
  for (long k = 0; k < n; ++k) {
    const double r = inner_radius + (k + 0.5) * dr;
    const int count = static_cast<int>(first_count + 6 * k);
    // Ring k owns the annulus [r - dr/2, r + dr/2], of area 2 pi r dr.
    layout.rings.push_back({r, count, 2.0 * r * dr / area / count, 2.0 * std::numbers::pi * r / count});
  }
  return layout;
}

}  // namespace hvi::geometry
