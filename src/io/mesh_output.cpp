#include "hvi/io/mesh_output.hpp"

#include <algorithm>

#include "hvi/material/radial_return.hpp"

namespace hvi::io {

namespace {

// The element fields of docs/output.md (particle names, element_ prefix): the mean over the points.
constexpr const char* kPointFields[] = {"density", "pressure", "plastic_strain", "damage", "temperature",
                                        "internal_energy"};

int point_column(const fem::ElementSet& el, const std::string& name) {
  const fem::ElementColumns& c = el.col;
  if (name == "density") return c.density;
  if (name == "pressure") return c.pressure;
  if (name == "plastic_strain") return c.plastic_strain;
  if (name == "damage") return c.damage;
  if (name == "temperature") return c.temperature;
  return c.internal_energy;
}

}  // namespace

XdmfGrid mesh_grid(std::int64_t nodes, std::int64_t elements) {
  XdmfGrid grid;
  grid.name = "mesh";
  grid.points = nodes;
  grid.cells = elements;
  grid.geometry = "/mesh/node_position";
  grid.topology = "/mesh/connectivity";
  grid.topology_type = XdmfTopology::Hexahedron;
  grid.point_attributes = {{"node_id", "/mesh/node_id", 1, XdmfNumber::UInt64},
                           {"velocity", "/mesh/node_velocity", 3, XdmfNumber::Float64},
                           {"displacement", "/mesh/node_displacement", 3, XdmfNumber::Float64},
                           {"node_mass", "/mesh/node_mass", 1, XdmfNumber::Float64}};
  grid.cell_attributes = {{"element_id", "/mesh/element_id", 1, XdmfNumber::UInt64},
                          {"mass", "/mesh/element_mass", 1, XdmfNumber::Float64},
                          {"von_mises", "/mesh/element_von_mises", 1, XdmfNumber::Float64},
                          {"stress", "/mesh/element_stress", 6, XdmfNumber::Float64}};
  for (const char* name : kPointFields)
    grid.cell_attributes.push_back({name, std::string("/mesh/element_") + name, 1, XdmfNumber::Float64});
  grid.cell_attributes.push_back({"body", "/mesh/element_body", 1, XdmfNumber::Int32});
  grid.cell_attributes.push_back({"material", "/mesh/element_material", 1, XdmfNumber::Int32});
  grid.cell_attributes.push_back({"eroded", "/mesh/eroded", 1, XdmfNumber::UInt8});
  grid.cell_attributes.push_back({"rank", "/mesh/element_rank", 1, XdmfNumber::Int32});
  return grid;
}

void write_mesh(H5File& file, const MeshOutputInput& in) {
  const fem::NodeSet& nodes = *in.nodes;
  const fem::ElementSet& el = *in.elements;
  const std::size_t n = nodes.n_owned, m = el.n_owned;
  long long local[2] = {static_cast<long long>(n), static_cast<long long>(m)}, global[2] = {0, 0};
  MPI_Allreduce(local, global, 2, MPI_LONG_LONG, MPI_SUM, file.comm());
  if (global[1] == 0) return;

  file.write_rows<std::uint64_t>("/mesh/node_id", nodes.id().first(n));
  file.write_rows<double>("/mesh/node_position", nodes.f64(nodes.col.position).first(3 * n), 3);
  file.write_rows<double>("/mesh/node_velocity", in.node_velocity.first(3 * n), 3);
  file.write_rows<double>("/mesh/node_mass", nodes.f64(nodes.col.mass).first(n));
  // x - x0: what ParaView's Warp By Vector needs to show the deformation at scale.
  const auto x = nodes.f64(nodes.col.position), x0 = nodes.f64(nodes.col.initial_position);
  std::vector<double> displacement(3 * n);
  for (std::size_t k = 0; k < 3 * n; ++k) displacement[k] = x[k] - x0[k];
  file.write_rows<double>("/mesh/node_displacement", std::span<const double>(displacement), 3);

  file.write_rows<std::uint64_t>("/mesh/element_id", el.id().first(m));
  const auto conn = el.connectivity();
  std::vector<std::int64_t> rows(8 * m);
  for (std::size_t k = 0; k < 8 * m; ++k) rows[k] = in.node_file_row[static_cast<std::size_t>(conn[k])];
  file.write_rows<std::int64_t>("/mesh/connectivity", std::span<const std::int64_t>(rows), 8);
  file.write_rows<double>("/mesh/element_mass", el.f64(el.col.mass).first(m));

  const int P = el.points();
  std::vector<double> mean(m);
  for (const char* name : kPointFields) {
    const auto values = el.f64(point_column(el, name));
    for (std::size_t e = 0; e < m; ++e) {
      double sum = 0.0;
      for (int g = 0; g < P; ++g) sum += values[P * e + g];
      mean[e] = sum / P;
    }
    file.write_rows<double>(std::string("/mesh/element_") + name, std::span<const double>(mean));
  }
  const auto s = el.f64(el.col.stress_dev), pressure = el.f64(el.col.pressure);
  std::vector<double> stress(6 * m);
  for (std::size_t e = 0; e < m; ++e) {
    material::Voigt6 d{};
    double p = 0.0;
    for (int g = 0; g < P; ++g) {
      for (int k = 0; k < 6; ++k) d[k] += s[6 * (P * e + g) + k] / P;
      p += pressure[P * e + g] / P;
    }
    mean[e] = material::von_mises(d);
    cauchy_tensor6(d.data(), p, &stress[6 * e]);
  }
  file.write_rows<double>("/mesh/element_von_mises", std::span<const double>(mean));
  file.write_rows<double>("/mesh/element_stress", std::span<const double>(stress), 6);
  file.write_rows<std::int32_t>("/mesh/element_body", el.i32(el.col.body).first(m));
  file.write_rows<std::int32_t>("/mesh/element_material", el.i32(el.col.material).first(m));
  file.write_rows<std::uint8_t>("/mesh/eroded", el.u8(el.col.eroded).first(m));
  const std::vector<std::int32_t> rank(m, in.rank);
  file.write_rows<std::int32_t>("/mesh/element_rank", std::span<const std::int32_t>(rank));
}

}  // namespace hvi::io
