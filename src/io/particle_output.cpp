#include "hvi/io/particle_output.hpp"

#include <algorithm>
#include <cstdint>

#include "hvi/material/radial_return.hpp"

namespace hvi::io {

namespace {

const std::vector<std::string>& extra_names() {
  static const std::vector<std::string> names{"internal_energy", "stress", "initial_position", "fragment"};
  return names;
}

bool wants(const std::vector<std::string>& fields, const std::string& name) {
  return std::find(fields.begin(), fields.end(), name) != fields.end();
}

template <class T>
void write_column(H5File& file, const std::string& name, std::span<const T> data, std::size_t n, int ncomp) {
  file.write_rows<T>("/particles/" + name, data.first(n * ncomp), ncomp);
}

}  // namespace

bool is_extra_particle_field(const std::string& name) { return wants(extra_names(), name); }

XdmfGrid particle_grid(std::int64_t points, const std::vector<std::string>& extra_fields) {
  XdmfGrid grid;
  grid.name = "particles";
  grid.points = points;
  grid.geometry = "/particles/position";
  grid.topology = "/particles/vertex";
  auto add = [&](const char* name, int components, XdmfNumber number = XdmfNumber::Float64) {
    grid.point_attributes.push_back({name, std::string("/particles/") + name, components, number});
  };
  add("id", 1, XdmfNumber::UInt64);
  add("velocity", 3);
  add("mass", 1);
  add("density", 1);
  add("pressure", 1);
  add("von_mises", 1);
  add("plastic_strain", 1);
  add("damage", 1);
  add("temperature", 1);
  add("smoothing_length", 1);
  add("body", 1, XdmfNumber::Int32);
  add("material", 1, XdmfNumber::Int32);
  add("failed", 1, XdmfNumber::UInt8);
  add("rank", 1, XdmfNumber::Int32);
  if (wants(extra_fields, "internal_energy")) add("internal_energy", 1);
  if (wants(extra_fields, "stress")) add("stress", 6);
  if (wants(extra_fields, "initial_position")) add("initial_position", 3);
  if (wants(extra_fields, "fragment")) add("fragment", 1, XdmfNumber::Int64);
  return grid;
}

XdmfGrid write_particles(H5File& file, const sph::ParticleSet& p, std::span<const double> velocity,
                         const std::vector<std::string>& extra_fields, int rank,
                         std::span<const std::int64_t> fragment) {
  const std::size_t n = p.n_owned;
  const sph::ParticleColumns& col = p.col;
  write_column<std::uint64_t>(file, "id", p.id(), n, 1);
  // The Polyvertex vertex list: each particle's row in this file.
  std::vector<std::int64_t> vertex(n);
  const std::int64_t first_row = exclusive_row_offset(static_cast<std::int64_t>(n), file.comm());
  for (std::size_t i = 0; i < n; ++i) vertex[i] = first_row + static_cast<std::int64_t>(i);
  write_column<std::int64_t>(file, "vertex", std::span<const std::int64_t>(vertex), n, 1);
  write_column<double>(file, "position", p.f64(col.position), n, 3);
  write_column<double>(file, "velocity", velocity, n, 3);
  for (const auto& [name, column] : {std::pair{"mass", col.mass}, {"density", col.density}, {"pressure", col.pressure},
                                     {"plastic_strain", col.plastic_strain}, {"damage", col.damage},
                                     {"temperature", col.temperature}, {"smoothing_length", col.smoothing_length}})
    write_column<double>(file, name, p.f64(column), n, 1);

  const auto s = p.f64(col.stress_dev);
  std::vector<double> von_mises(n);
  for (std::size_t i = 0; i < n; ++i) {
    material::Voigt6 d;
    std::copy(&s[6 * i], &s[6 * i] + 6, d.begin());
    von_mises[i] = material::von_mises(d);
  }
  write_column<double>(file, "von_mises", std::span<const double>(von_mises), n, 1);
  write_column<std::int32_t>(file, "body", p.i32(col.body), n, 1);
  write_column<std::int32_t>(file, "material", p.i32(col.material), n, 1);
  // 0 or 1 (docs/output.md): a particle removed in vacuum (sph::Removed) has failed too.
  const auto failure = p.u8(col.failed);
  std::vector<std::uint8_t> failed(n);
  for (std::size_t i = 0; i < n; ++i) failed[i] = failure[i] != 0 ? 1 : 0;
  write_column<std::uint8_t>(file, "failed", std::span<const std::uint8_t>(failed), n, 1);
  const std::vector<std::int32_t> ranks(n, rank);
  write_column<std::int32_t>(file, "rank", std::span<const std::int32_t>(ranks), n, 1);

  if (wants(extra_fields, "internal_energy"))
    write_column<double>(file, "internal_energy", p.f64(col.internal_energy), n, 1);
  if (wants(extra_fields, "stress")) {
    const auto pressure = p.f64(col.pressure);
    std::vector<double> stress(6 * n);
    for (std::size_t i = 0; i < n; ++i) cauchy_tensor6(&s[6 * i], pressure[i], &stress[6 * i]);
    write_column<double>(file, "stress", std::span<const double>(stress), n, 6);
  }
  if (wants(extra_fields, "initial_position"))
    write_column<double>(file, "initial_position", p.f64(col.initial_position), n, 3);
  if (wants(extra_fields, "fragment")) write_column<std::int64_t>(file, "fragment", fragment, n, 1);

  long long local = static_cast<long long>(n), total = 0;
  MPI_Allreduce(&local, &total, 1, MPI_LONG_LONG, MPI_SUM, file.comm());
  return particle_grid(total, extra_fields);
}

}  // namespace hvi::io
