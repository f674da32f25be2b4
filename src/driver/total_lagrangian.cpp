// Total-Lagrangian SPH (thesis 3.3.26-30; Vignjevic et al.): kernels and their gradients are taken in
// the reference (initial) configuration, between the bonded pairs found there once and for all, so
// the neighbourhood never changes and the tensile instability of updated-Lagrangian SPH does not
// arise. With the corrected reference gradient g_ab = B0_a grad0 W_ab:
//   F_a    = sum_b V0_b (x_b - x_a) (x) g_ab          (3.3.28, exact for homogeneous deformation)
//   dF_a/dt = sum_b V0_b (v_b - v_a) (x) g_ab,   L = dF/dt F^-1,   rho = rho0 / J   (3.3.26)
//   dv_a/dt = sum_b m_b (P_a B0_a + P_b B0_b) grad0 W_ab / (rho0_a rho0_b),   P = J sigma F^-T  (3.3.29)
// and the energy equation is the material update's sigma : L / rho = P : dF/dt / rho0 (3.3.30), so
// momentum and semi-discrete energy are conserved as in the updated form. The stress update is the
// shared material code (Jaumann rate with L). Both sums are the corrected pair loops of
// particle_rates.hpp run on reference positions and densities; the artificial viscosity acts in the
// current configuration (a rigid rotation must not dissipate). Bonds join particles of the same body
// (other bodies meet through walls); a failed particle breaks its bonds (pair_activity.hpp).
#include <Eigen/Dense>

#include "hvi/core/timers.hpp"
#include "hvi/driver/simulation.hpp"
#include "hvi/sph/particle_rates.hpp"

namespace hvi::driver {

void Simulation::rebuild_reference_list() {
  sph::ParticleSet& p = particles_;
  sph::build_neighbour_list(p.f64(p.col.initial_position), p.f64(p.col.initial_smoothing_length), p.id(),
                            p.n_owned, support_, 0.0, list_);
  sph::keep_pairs_within_groups(p.i32(p.col.body), list_);
  // The bonds never change, but the halo holding them is rebuilt when particles have moved by half
  // the skin (needs_rebuild).
  list_.skin = skin_;
  const auto mat = p.i32(p.col.material);
  auto rho0 = p.f64(p.col.reference_density);
  for (std::size_t i = 0; i < p.n_total(); ++i) rho0[i] = materials_[mat[i]].rho0;
}

double Simulation::longest_bond() const {
  const sph::ParticleSet& p = particles_;
  if (list_.rows() != p.n_total()) return 0.0;  // before the first list
  const auto x = p.f64(p.col.position);
  double longest2 = 0.0;
  for (std::size_t a = 0; a < list_.rows(); ++a)
    for (std::int32_t k = list_.offsets[a]; k < list_.offsets[a + 1]; ++k) {
      if (!pair_active_.empty() && !pair_active_[k]) continue;
      const std::int32_t b = list_.neighbours[k];
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c) d2 += (x[3 * a + c] - x[3 * b + c]) * (x[3 * a + c] - x[3 * b + c]);
      longest2 = std::max(longest2, d2);
    }
  return std::sqrt(longest2);
}

void Simulation::compute_forces_total_lagrangian() {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  if (rebuild_needed_) {
    ScopedPhase phase(Phase::Rebuild);
    rebuild();
  } else {
    ScopedPhase phase(Phase::HaloExchange);
    decomposition_.halo().bcast(p.table, {col.position, col.velocity});
  }
  update_pair_activity();

  // Reference geometry: X, h0, rho0.
  sph::KinematicsInput reference;
  reference.position = p.f64(col.initial_position);
  reference.velocity = p.f64(col.velocity);
  reference.mass = p.f64(col.mass);
  reference.smoothing_length = p.f64(col.initial_smoothing_length);
  reference.density = p.f64(col.reference_density);
  reference.n_owned = p.n_owned;
  reference.list = &list_;
  reference.pair_active = pair_active_;
  gradient_scratch_.resize(15 * p.n_total());
  {
    ScopedPhase phase(Phase::VelocityGradient);
    // dF/dt from the velocities, F from the positions (the same sum with x in place of v).
    sph::calc_velocity_gradient_for_particles(model_.sph.kernel, sph::PairForm::Corrected, reference,
                                              {p.f64(col.velocity_gradient), p.f64(col.gradient_correction),
                                               gradient_scratch_});
    sph::KinematicsInput positions = reference;
    positions.velocity = p.f64(col.position);
    sph::calc_velocity_gradient_for_particles(model_.sph.kernel, sph::PairForm::Corrected, positions,
                                              {p.f64(col.deformation_gradient), p.f64(col.gradient_correction),
                                               gradient_scratch_});
  }
  {
    ScopedPhase phase(Phase::MaterialUpdate);
    update_materials_total_lagrangian();
    update_viscosity_switch();
  }
  {
    ScopedPhase phase(Phase::HaloExchange);
    bcast_material_state();
  }
  update_pair_activity();
  reference.pair_active = pair_active_;

  ScopedPhase phase(Phase::Forces);
  // Stress: reference gradients, no viscosity.
  sph::ForceInput stress;
  stress.kinematics = reference;
  stress.sound_speed = p.f64(col.sound_speed);
  stress.pair_stress = p.f64(col.pair_stress);
  stress.viscosity = {0.0, 0.0, model_.sph.viscosity.eps};
  std::vector<double> heating_unused(p.n_total()), signal_unused(p.n_total());
  sph::calc_forces_for_particles(model_.sph.kernel, sph::PairForm::Corrected, stress,
                                 {p.f64(col.acceleration), heating_unused, signal_unused});
  // Viscosity: the current configuration, no stress.
  sph::ForceInput viscous;
  viscous.kinematics = reference;
  viscous.kinematics.position = p.f64(col.position);
  viscous.kinematics.smoothing_length = p.f64(col.smoothing_length);
  viscous.kinematics.density = p.f64(col.density);
  zero_stress_.assign(9 * p.n_total(), 0.0);
  viscous.pair_stress = zero_stress_;
  viscous.sound_speed = p.f64(col.sound_speed);
  viscous.viscosity = model_.sph.viscosity;
  if (viscosity_switched()) viscous.viscosity_switch = p.f64(col.viscosity_switch);
  std::vector<double> viscous_acceleration(3 * p.n_total());
  sph::calc_forces_for_particles(model_.sph.kernel, sph::PairForm::Corrected, viscous,
                                 {viscous_acceleration, p.f64(col.heating_rate), p.f64(col.signal_rate)});
  auto acceleration = p.f64(col.acceleration);
  for (std::size_t k = 0; k < 3 * p.n_owned; ++k) acceleration[k] += viscous_acceleration[k];
}

void Simulation::update_materials_total_lagrangian() {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  const auto F = p.f64(col.deformation_gradient);
  auto Fdot = p.f64(col.velocity_gradient);  // holds dF/dt on entry, L on exit (as in the updated form)
  const auto B0 = p.f64(col.gradient_correction), rho0 = p.f64(col.reference_density);
  const auto h0 = p.f64(col.initial_smoothing_length);
  auto h = p.f64(col.smoothing_length), Q = p.f64(col.pair_stress);
  const auto s = p.f64(col.stress_dev), pressure = p.f64(col.pressure);
  bool sound = true;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>> Fi(&F[9 * i]), Fdoti(&Fdot[9 * i]);
    const double J = Fi.determinant();
    if (!(J > 0.0)) {
      sound = false;
      continue;
    }
    const Eigen::Matrix3d F_inv = Fi.inverse();
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> L = Fdoti * F_inv;
    std::copy(L.data(), L.data() + 9, &Fdot[9 * i]);
    // The time-step length follows the deformation: h = h0 J^(1/3) (the bonds keep their kernels).
    h[i] = h0[i] * std::cbrt(J);
    sound &= update_material_of_particle(i, L.data(), rho0[i] / J);

    // First Piola-Kirchhoff P = J sigma F^-T, paired as P B0 (3.3.27, 3.3.29).
    const double* d = &s[6 * i];
    Eigen::Matrix3d sigma;
    sigma << d[0] - pressure[i], d[5], d[4], d[5], d[1] - pressure[i], d[3], d[4], d[3], d[2] - pressure[i];
    Eigen::Matrix3d B;
    const double* b = &B0[6 * i];
    B << b[0], b[5], b[4], b[5], b[1], b[3], b[4], b[3], b[2];
    const Eigen::Matrix<double, 3, 3, Eigen::RowMajor> PB = J * sigma * F_inv.transpose() * B;
    std::copy(PB.data(), PB.data() + 9, &Q[9 * i]);
  }
  check_material_state(sound);
}

}  // namespace hvi::driver
