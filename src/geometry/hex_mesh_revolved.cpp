// Revolved profile: the O-grid disk of the largest radius in every axial slab, scaled to the
// profile's radius at the slab's faces. Slab faces fall on every profile point, so each straight
// piece of the profile is followed exactly (its slabs are frustums of the scaled section).
#include <algorithm>

#include "hex_mesh_sections.hpp"
#include "hvi/geometry/axis_frame.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"

namespace hvi::geometry {

HexMesh mesh_revolved(const deck::Shape& revolved, double spacing) {
  const auto& profile = revolved.profile;
  double widest = 0.0;
  for (const auto& point : profile) widest = std::max(widest, point[1]);
  // A section of radius 0 would collapse its elements: hold the radius at a small minimum instead.
  const double min_radius = kRevolvedMinRadiusFraction * std::min(spacing, widest);

  std::vector<double> level_z{profile.front()[0]};
  std::vector<double> level_radius{std::max(min_radius, profile.front()[1])};
  for (std::size_t i = 0; i + 1 < profile.size(); ++i) {
    const auto& [za, ra] = profile[i];
    const auto& [zb, rb] = profile[i + 1];
    const int slabs = detail::cells_along(zb - za, spacing);
    for (int k = 1; k <= slabs; ++k) {
      const double t = static_cast<double>(k) / slabs;
      level_z.push_back(k == slabs ? zb : za + t * (zb - za));
      level_radius.push_back(std::max(min_radius, ra + t * (rb - ra)));
    }
  }

  const AxisFrame frame = make_axis_frame(revolved.base, revolved.axis);
  const detail::QuadSection unit_disk = detail::disk_section(1.0, detail::disk_division(widest, spacing));
  return detail::extrude_section(unit_disk, static_cast<int>(level_z.size()) - 1,
                                 [&](const detail::Vec2& p, int level) {
                                   const double r = level_radius[level];
                                   return frame.to_world({r * p[0], r * p[1], level_z[level]});
                                 });
}

}  // namespace hvi::geometry
