#pragma once
// The particles of a run: one FieldTable row per particle, owned rows [0, n_owned) first, ghost
// rows [n_owned, rows()) after them (copies of neighbours' particles, refreshed by halo exchanges).
// Vectors are stored xyz-interleaved ([3N]); the symmetric stress deviator as 6-vectors in Voigt
// order xx, yy, zz, yz, xz, xy (thesis 3.2.5).
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvi/core/field_table.hpp"

namespace hvi::sph {

// Bits of the per-particle constraint mask (docs/deck.md [[boundary]] fix = ["x", "y", "z"]).
enum FixBits : std::uint8_t { kFixX = 1, kFixY = 2, kFixZ = 4 };

struct ParticleColumns {
  // State (persistent: migrates and is checkpointed)
  int id, body, material, failed, fix_mask;
  int position, velocity, initial_position, fix_velocity;
  int mass, spacing, contact_radius, contact_depth, contact_stick, density, smoothing_length, initial_smoothing_length, internal_energy, pressure, stress_dev;
  int plastic_strain, plastic_strain_rate, temperature, damage, plastic_work, critical_work;
  int burn_fraction, lighting_time;
  // Tie with offset (driver/ties.hpp): 1 + the segment id (6 element + face) the particle is tied
  // to, 0 when it is free; its local coordinates and offset there; the rank owning that element.
  int tie_segment, tie_xi, tie_eta, tie_offset, tie_rank;
  // The largest contact radius of the particle against other SPH bodies: half its distance at t = 0
  // to the nearest particle of a body it is in penalty contact with (contact/particle_contact.hpp).
  int pair_contact_cap;
  // Per-step scratch
  int sound_speed, gradient_correction, pair_stress, acceleration, deformation_gradient, reference_density, velocity_gradient, heating_rate, signal_rate, viscosity_switch;
  int kick_velocity;  // compatible energy: mean velocity over each half kick (driver/compatible_energy.cpp)
  int position_at_build, smoothing_length_at_build;
};

class ParticleSet {
 public:
  ParticleSet();

  FieldTable table;
  ParticleColumns col;
  std::size_t n_owned = 0;

  std::size_t n_total() const { return table.rows(); }
  std::size_t n_ghost() const { return table.rows() - n_owned; }

  std::span<double> f64(int column) { return table.get<double>(column); }
  std::span<const double> f64(int column) const { return table.get<double>(column); }
  std::span<std::uint64_t> id() { return table.get<std::uint64_t>(col.id); }
  std::span<const std::uint64_t> id() const { return table.get<std::uint64_t>(col.id); }
  std::span<std::int32_t> i32(int column) { return table.get<std::int32_t>(column); }
  std::span<const std::int32_t> i32(int column) const { return table.get<std::int32_t>(column); }
  std::span<std::uint8_t> u8(int column) { return table.get<std::uint8_t>(column); }
  std::span<const std::uint8_t> u8(int column) const { return table.get<std::uint8_t>(column); }
};

}  // namespace hvi::sph
