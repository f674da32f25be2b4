#include <cmath>

#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/particles_from_shape.hpp"
#include "solid_of_revolution.hpp"

namespace hvi::geometry {

bool perforated_plate_contains_local(const deck::Shape& plate, const Vec3& local) {
  const double hx = 0.5 * plate.size[0], hy = 0.5 * plate.size[1];
  if (std::abs(local[0]) > hx || std::abs(local[1]) > hy || std::abs(local[2]) > 0.5 * plate.thickness) return false;
  // The nearest hole centre: cells of `pitch` from the plate's corner.
  const double i = std::min(std::floor((local[0] + hx) / plate.pitch), plate.holes[0] - 1.0);
  const double j = std::min(std::floor((local[1] + hy) / plate.pitch), plate.holes[1] - 1.0);
  const double dx = local[0] - (-hx + (i + 0.5) * plate.pitch), dy = local[1] - (-hy + (j + 0.5) * plate.pitch);
  return dx * dx + dy * dy >= plate.hole_radius * plate.hole_radius;
}

bool shape_contains(const deck::Shape& shape, const Vec3& p) {
  if (shape.kind == deck::ShapeKind::PerforatedPlate)
    return perforated_plate_contains_local(shape, shape_frame(shape).to_local(p));
  if (shape.kind == deck::ShapeKind::Box) {
    for (int i = 0; i < 3; ++i)
      if (p[i] < shape.min[i] || p[i] > shape.max[i]) return false;
    return true;
  }
  const SolidOfRevolution solid(shape);
  return solid.contains_local(solid.frame().to_local(p));
}

}  // namespace hvi::geometry
