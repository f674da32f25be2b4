#include <numbers>

#include "hvi/geometry/particles_from_shape.hpp"
#include "solid_of_revolution.hpp"

namespace hvi::geometry {

double shape_volume(const deck::Shape& shape) {
  if (shape.kind == deck::ShapeKind::PerforatedPlate)
    return (shape.size[0] * shape.size[1] -
            shape.holes[0] * shape.holes[1] * std::numbers::pi * shape.hole_radius * shape.hole_radius) *
           shape.thickness;
  if (shape.kind == deck::ShapeKind::Box) {
    double volume = 1.0;
    for (int i = 0; i < 3; ++i) volume *= shape.max[i] - shape.min[i];
    return volume;
  }
  const SolidOfRevolution solid(shape);
  return solid.volume(solid.z_begin(), solid.z_end());
}

}  // namespace hvi::geometry
