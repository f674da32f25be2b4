// Cylinder (O-grid section) and tube (annulus section), extruded from `base` along `axis`.
#include <cmath>
#include <numbers>

#include "hex_mesh_sections.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

HexMesh mesh_cylinder(const deck::Shape& cylinder, double spacing) {
  const AxisFrame frame = make_axis_frame(cylinder.base, cylinder.axis);
  const bool tube = cylinder.inner_radius > 0.0;
  // Tube: about `spacing` around the mean circumference.
  const detail::QuadSection section =
      tube ? detail::annulus_section(
                 cylinder.inner_radius, cylinder.radius,
                 std::max(3, detail::cells_along(std::numbers::pi * (cylinder.radius + cylinder.inner_radius), spacing)),
                 detail::cells_along(cylinder.radius - cylinder.inner_radius, spacing))
           : detail::disk_section(cylinder.radius, detail::disk_division(cylinder.radius, spacing));
  const int layers = detail::cells_along(cylinder.length, spacing);
  return detail::extrude_section(section, layers, [&](const detail::Vec2& p, int level) {
    return frame.to_world({p[0], p[1], cylinder.length * level / layers});
  });
}

}  // namespace hvi::geometry
