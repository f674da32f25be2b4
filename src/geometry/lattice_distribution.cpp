// Lattice distribution (thesis 4.4.1, Fig. 4.5): particles on an equidistant lattice covering the
// shape, those outside removed. It meets criteria (i) and (ii) exactly and (iii) only up to the
// staircase of the cut, which is why every particle gets the same share of the exact shape volume.
#include <algorithm>
#include <array>
#include <cmath>
#include <vector>

#include "distributions.hpp"
#include "solid_of_revolution.hpp"

namespace hvi::geometry {

namespace {

// Lattice positions first + i * step, i = 0..count-1, along one axis of the shape frame.
struct LatticeAxis {
  double first = 0.0;
  double step = 0.0;
  long count = 0;
};

long count_along(double lo, double hi, double dx) {
  return std::max(1L, std::lround((hi - lo) / dx));
}

// A box is filled exactly: [lo, hi] is cut into n equal cells with the particle at each centre.
LatticeAxis fitted_axis(double lo, double hi, double dx) {
  const long n = count_along(lo, hi, dx);
  const double step = (hi - lo) / n;
  return {lo + 0.5 * step, step, n};
}

// Round shapes keep spacing dx, centred on the middle of [lo, hi] so the pattern is mirror-symmetric
// about the axis (the parity of n decides whether a lattice line runs along it). No lattice point
// beyond these n falls inside [lo, hi], so nothing the cut would keep is missing.
LatticeAxis centred_axis(double lo, double hi, double dx) {
  const long n = count_along(lo, hi, dx);
  return {0.5 * (lo + hi) - 0.5 * (n - 1) * dx, dx, n};
}

template <class Inside>
std::vector<Vec3> cut_lattice(const std::array<LatticeAxis, 3>& axes, const AxisFrame& frame,
                              Inside inside) {
  std::vector<Vec3> positions;
  for (long k = 0; k < axes[2].count; ++k)
    for (long j = 0; j < axes[1].count; ++j)
      for (long i = 0; i < axes[0].count; ++i) {
        const Vec3 local{axes[0].first + i * axes[0].step, axes[1].first + j * axes[1].step,
                         axes[2].first + k * axes[2].step};
        if (inside(local)) positions.push_back(frame.to_world(local));
      }
  return positions;
}

}  // namespace

ParticleCloud lattice_particles(const deck::Body& body) {
  const deck::Shape& shape = body.shape;
  const double dx = body.spacing;
  ParticleCloud cloud;
  double spacing = dx;
  if (shape.kind == deck::ShapeKind::PerforatedPlate) {
    // A box in the plate's frame, filled like a box, the holes cut out.
    const double hx = 0.5 * shape.size[0], hy = 0.5 * shape.size[1], hz = 0.5 * shape.thickness;
    const std::array<LatticeAxis, 3> axes{fitted_axis(-hx, hx, dx), fitted_axis(-hy, hy, dx), fitted_axis(-hz, hz, dx)};
    cloud.position = cut_lattice(axes, shape_frame(shape),
                                 [&shape](const Vec3& local) { return perforated_plate_contains_local(shape, local); });
    spacing = std::cbrt(axes[0].step * axes[1].step * axes[2].step);
  } else if (shape.kind == deck::ShapeKind::Box) {
    const std::array<LatticeAxis, 3> axes{fitted_axis(shape.min[0], shape.max[0], dx),
                                          fitted_axis(shape.min[1], shape.max[1], dx),
                                          fitted_axis(shape.min[2], shape.max[2], dx)};
    // Every cell centre is inside the box; the cells are not cubes, so the spacing is their
    // geometric-mean edge (dx when the box edges are multiples of dx).
    cloud.position = cut_lattice(axes, AxisFrame{}, [](const Vec3&) { return true; });
    spacing = std::cbrt(axes[0].step * axes[1].step * axes[2].step);
  } else {
    // Lattice axes along the shape frame: e1, e2 across the axis, the third along it.
    const SolidOfRevolution solid(shape);
    const double r = solid.max_radius();
    const std::array<LatticeAxis, 3> axes{centred_axis(-r, r, dx), centred_axis(-r, r, dx),
                                          centred_axis(solid.z_begin(), solid.z_end(), dx)};
    cloud.position = cut_lattice(axes, solid.frame(),
                                 [&solid](const Vec3& local) { return solid.contains_local(local); });
  }
  const std::size_t n = cloud.position.size();
  if (n == 0) return cloud;
  cloud.volume.assign(n, shape_volume(shape) / static_cast<double>(n));
  cloud.spacing.assign(n, spacing);
  return cloud;
}

}  // namespace hvi::geometry
