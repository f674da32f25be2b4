// The mass points of a field output (radiograph_scene.hpp).
#include "radiograph_scene.hpp"

#include <mpi.h>

#include <cmath>
#include <cstdint>

#include "hvi/io/h5file.hpp"

namespace hvi::analysis {

Scene read_scene(const std::string& path) {
  const io::H5File file = io::H5File::open_read(path, MPI_COMM_SELF);
  Scene scene;
  scene.time = file.read_attribute_double("/", "time");
  if (file.exists("/particles/position")) {
    const std::int64_t n = file.rows("/particles/position");
    const auto x = file.read_rows<double>("/particles/position", 0, n);
    const auto m = file.read_rows<double>("/particles/mass", 0, n);
    const auto rho = file.read_rows<double>("/particles/density", 0, n);
    const auto material = file.read_rows<std::int32_t>("/particles/material", 0, n);
    const auto body = file.read_rows<std::int32_t>("/particles/body", 0, n);
    std::vector<std::int64_t> fragment;
    if (file.exists("/particles/fragment")) fragment = file.read_rows<std::int64_t>("/particles/fragment", 0, n);
    for (std::int64_t i = 0; i < n; ++i)
      scene.points.push_back({{x[3 * i], x[3 * i + 1], x[3 * i + 2]}, m[i], std::cbrt(m[i] / rho[i]), material[i], body[i],
                              fragment.empty() ? -1 : static_cast<long long>(fragment[i])});
  }
  if (file.exists("/mesh/connectivity")) {
    const std::int64_t nodes = file.rows("/mesh/node_position"), elements = file.rows("/mesh/connectivity");
    const auto x = file.read_rows<double>("/mesh/node_position", 0, nodes);
    const auto corners = file.read_rows<std::int64_t>("/mesh/connectivity", 0, elements);
    const auto m = file.read_rows<double>("/mesh/element_mass", 0, elements);
    const auto rho = file.read_rows<double>("/mesh/element_density", 0, elements);
    const auto material = file.read_rows<std::int32_t>("/mesh/element_material", 0, elements);
    const auto body = file.read_rows<std::int32_t>("/mesh/element_body", 0, elements);
    const auto eroded = file.read_rows<std::uint8_t>("/mesh/eroded", 0, elements);
    // Corner signs of the VTK hexahedron (hex_geometry.hpp): nodes 0-3 at zeta = -1, 4-7 at +1.
    static const int kSign[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                                    {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};
    for (std::int64_t e = 0; e < elements; ++e) {
      if (eroded[e] != 0) continue;
      const double mass = m[e] / 8.0, size = std::cbrt(mass / rho[e]);
      for (const auto& octant : kSign) {
        std::array<double, 3> p{0, 0, 0};
        for (int c = 0; c < 8; ++c) {
          // Trilinear shape function of corner c at the octant centre (xi = octant / 2).
          double w = 0.125;
          for (int d = 0; d < 3; ++d) w *= 1.0 + 0.5 * kSign[c][d] * octant[d];
          const std::int64_t node = corners[8 * e + c];
          for (int d = 0; d < 3; ++d) p[d] += w * x[3 * node + d];
        }
        scene.points.push_back({p, mass, size, material[e], body[e], -1});
      }
    }
  }
  return scene;
}

}  // namespace hvi::analysis
