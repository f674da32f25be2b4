#pragma once
// The hexahedral elements of a run: one FieldTable row per element, owned rows [0, n_owned) (docs/design.md
// "Data"). Nodes live in their own table; `connectivity` holds 8 row indices into it per element, in
// the order of hex_geometry.hpp. Each element carries one material point (one-point element) or eight
// (B-bar element, one per Gauss point, in the order of the nodes): the material columns have
// `points()` components per row (the stress deviator 6 per point, Voigt order xx yy zz yz xz xy), and
// use the particles' column names so output and checkpoints treat both alike.
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvi/core/field_table.hpp"

namespace hvi::fem {

// How many material points each element stores (deck [fem] / [[body]] element, model.hpp):
//   OnePoint:   every element is a one-point element (Flanagan-Belytschko + hourglass control);
//   EightPoint: some body has B-bar or assumed-strain elements (one material point per Gauss point);
//               a one-point element of such a set keeps its one state in all 8.
enum class ElementFormulation { OnePoint, EightPoint };

int points_per_element(ElementFormulation formulation);

struct ElementColumns {
  // State (persistent: migrates and is checkpointed)
  int id, body, material, eroded, connectivity;
  int mass, reference_volume, volume, sound_speed, bulk_viscosity, hourglass_stress, lighting_time;
  // Material points (points() components each; stress_dev 6 points())
  int density, internal_energy, pressure, stress_dev, plastic_strain, plastic_strain_rate, temperature;
  int damage, plastic_work, critical_work, burn_fraction, failed;
  // Per-step scratch
  int time_step;
};

class ElementSet {
 public:
  explicit ElementSet(ElementFormulation formulation = ElementFormulation::OnePoint);

  FieldTable table;
  ElementColumns col;
  std::size_t n_owned = 0;

  ElementFormulation formulation() const { return formulation_; }
  int points() const { return points_per_element(formulation_); }
  std::size_t n_total() const { return table.rows(); }

  std::span<double> f64(int column) { return table.get<double>(column); }
  std::span<const double> f64(int column) const { return table.get<double>(column); }
  std::span<std::int32_t> i32(int column) { return table.get<std::int32_t>(column); }
  std::span<const std::int32_t> i32(int column) const { return table.get<std::int32_t>(column); }
  std::span<std::uint8_t> u8(int column) { return table.get<std::uint8_t>(column); }
  std::span<const std::uint8_t> u8(int column) const { return table.get<std::uint8_t>(column); }
  std::span<std::int64_t> connectivity() { return table.get<std::int64_t>(col.connectivity); }
  std::span<const std::int64_t> connectivity() const { return table.get<std::int64_t>(col.connectivity); }
  std::span<std::uint64_t> id() { return table.get<std::uint64_t>(col.id); }
  std::span<const std::uint64_t> id() const { return table.get<std::uint64_t>(col.id); }

 private:
  ElementFormulation formulation_;
};

}  // namespace hvi::fem
