// Structured box mesh: edges of about `spacing`, n = max(1, round(edge / spacing)) per direction.
#include "hex_mesh_sections.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

HexMesh mesh_box(const deck::Shape& box, double spacing) {
  const int nz = detail::cells_along(box.max[2] - box.min[2], spacing);
  const detail::QuadSection section =
      detail::rectangle_section(box.min[0], box.max[0], detail::cells_along(box.max[0] - box.min[0], spacing),
                                box.min[1], box.max[1], detail::cells_along(box.max[1] - box.min[1], spacing));
  return detail::extrude_section(section, nz, [&](const detail::Vec2& p, int level) {
    return Vec3{p[0], p[1], box.min[2] + (box.max[2] - box.min[2]) * level / nz};
  });
}

}  // namespace hvi::geometry
