// An SPH body's particles from a file (shape kind "particle_file", docs/deck.md): CSV with the
// header "x,y,z,volume" and one row per particle, in metres and cubic metres times the shape's
// scale. `hvi convert` writes these for LS-DYNA's *ELEMENT_SPH. Each particle's spacing is the cube
// root of its volume, as the lattice's dx and the cylindrical distribution's cell edges are.
#include <cmath>
#include <fstream>
#include <sstream>

#include "distributions.hpp"
#include "hvi/core/error.hpp"
#include "mesh_import_text.hpp"

namespace hvi::geometry {

ParticleCloud read_particle_file(const deck::Body& body) {
  const std::string& path = body.shape.particle_file;
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(body.shape.where, "file", "cannot read the particle file '" + path + "'");
  std::ostringstream buffer;
  buffer << in.rdbuf();
  const std::string text = buffer.str();
  detail::MeshText lines(text, path);
  const double scale = body.shape.mesh_scale, volume_scale = scale * scale * scale;
  ParticleCloud cloud;
  bool header = false;
  while (lines.next_line()) {
    const std::string_view line = detail::trim(lines.line());
    if (line.empty() || line[0] == '#') continue;
    const auto fields = detail::split_commas(line);
    if (!header) {
      if (fields.size() != 4 || detail::trim(fields[0]) != "x" || detail::trim(fields[1]) != "y" ||
          detail::trim(fields[2]) != "z" || detail::trim(fields[3]) != "volume")
        lines.fail("the first line must be the header x,y,z,volume, got '" + std::string(line) + "'");
      header = true;
      continue;
    }
    if (fields.size() != 4) lines.fail("expected 4 values x,y,z,volume, got " + std::to_string(fields.size()));
    double value[4];
    for (int c = 0; c < 4; ++c) {
      const auto number = detail::to_double(detail::trim(fields[c]));
      if (!number || !std::isfinite(*number))
        lines.fail(std::string("expected a number for ") + (c < 3 ? std::string(1, "xyz"[c]) : "volume") + ", got '" +
                   std::string(detail::trim(fields[c])) + "'");
      value[c] = *number;
    }
    if (!(value[3] > 0)) lines.fail("a particle's volume must be positive");
    cloud.position.push_back({value[0] * scale, value[1] * scale, value[2] * scale});
    cloud.volume.push_back(value[3] * volume_scale);
    cloud.spacing.push_back(std::cbrt(cloud.volume.back()));
  }
  if (cloud.position.empty()) lines.fail("the particle file holds no particles");
  return cloud;
}

}  // namespace hvi::geometry
