// Simulation: the SPH pass of a step (simulation.hpp): neighbour lists and halos, the velocity
// gradient, the material update to t^n and the pair forces (thesis 3.3), and the limit the pass puts
// on the next step.
#include <algorithm>
#include <cmath>
#include <limits>

#include "hvi/core/error.hpp"
#include "hvi/core/timers.hpp"
#include "hvi/driver/simulation.hpp"
#include "hvi/material/material_point.hpp"
#include "hvi/sph/pair_activity.hpp"
#include "hvi/sph/particle_rates.hpp"

namespace hvi::driver {

void Simulation::compute_forces_for_particles() {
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
  const sph::PairForm form = sph::pair_form(model_.sph);
  sph::KinematicsInput kinematics;
  kinematics.position = p.f64(col.position);
  kinematics.velocity = p.f64(col.velocity);
  kinematics.mass = p.f64(col.mass);
  kinematics.smoothing_length = p.f64(col.smoothing_length);
  kinematics.density = p.f64(col.density);
  kinematics.n_owned = p.n_owned;
  kinematics.list = &list_;
  kinematics.pair_active = pair_active_;
  kinematics.solid = solid_particles();
  gradient_scratch_.resize(15 * p.n_total());
  {
    ScopedPhase phase(Phase::VelocityGradient);
    sph::calc_velocity_gradient_for_particles(model_.sph.kernel, form, kinematics,
                                              {p.f64(col.velocity_gradient), p.f64(col.gradient_correction),
                                               gradient_scratch_});
  }
  {
    ScopedPhase phase(Phase::MaterialUpdate);
    update_materials_for_particles();
    update_viscosity_switch();
  }
  {
    ScopedPhase phase(Phase::HaloExchange);
    bcast_material_state();
  }
  update_pair_activity();  // particles that failed in this update leave the force loop already

  sph::ForceInput forces;
  forces.kinematics = kinematics;
  forces.kinematics.pair_active = pair_active_;
  forces.sound_speed = p.f64(col.sound_speed);
  forces.pair_stress = p.f64(col.pair_stress);
  forces.viscosity = model_.sph.viscosity;
  if (viscosity_switched()) forces.viscosity_switch = p.f64(col.viscosity_switch);
  sph::ForceOutput out{p.f64(col.acceleration), p.f64(col.heating_rate), p.f64(col.signal_rate)};
  if (compatible_energy()) {
    pair_viscosity_.resize(list_.neighbours.size());
    pair_gradient_.resize(list_.neighbours.size());
    out.pair_viscosity = pair_viscosity_;
    out.pair_gradient = pair_gradient_;
  }
  {
    ScopedPhase phase(Phase::Forces);
    sph::calc_forces_for_particles(model_.sph.kernel, form, forces, out);
  }
}

void Simulation::bcast_material_state() {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  std::vector<int> columns = {col.density, col.smoothing_length, col.pair_stress, col.sound_speed, col.failed};
  if (viscosity_switched()) columns.push_back(col.viscosity_switch);
  decomposition_.halo().bcast(p.table, columns);
}

std::span<const std::uint8_t> Simulation::solid_particles() {
  const sph::ParticleSet& p = particles_;
  const auto material = p.i32(p.col.material);
  solid_.resize(p.n_total());
  bool mixed = false;
  for (std::size_t i = 0; i < p.n_total(); ++i) {
    solid_[i] = materials_[material[i]].has_strength() ? 1 : 0;
    mixed = mixed || solid_[i] != solid_[0];
  }
  // One kind only (every model without products): nothing to leave out, the loop skips the test.
  return mixed ? std::span<const std::uint8_t>(solid_) : std::span<const std::uint8_t>();
}

bool Simulation::viscosity_switched() const {
  return model_.sph.viscosity.limiter == deck::ViscositySwitch::Balsara;
}

void Simulation::update_viscosity_switch() {
  if (!viscosity_switched()) return;
  // Solids only: in a fluid (explosion products, gases) and in failed material, which carries
  // pressure alone, the viscosity keeps its full strength. Products jetting along the ring of
  // decks/ring_2x1.toml blew up at 25 us with the switch on them (energy error +28 %).
  sph::ParticleSet& p = particles_;
  const auto L = p.f64(p.col.velocity_gradient), c = p.f64(p.col.sound_speed), h = p.f64(p.col.smoothing_length);
  const auto material = p.i32(p.col.material);
  const auto failed = p.u8(p.col.failed);
  auto f = p.f64(p.col.viscosity_switch);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    f[i] = materials_[material[i]].has_strength() && failed[i] == sph::Intact
               ? sph::balsara_switch(&L[9 * i], c[i], h[i])
               : 1.0;
}

void Simulation::update_pair_activity() {
  // Purely local: each rank decides for its own listed pairs from flags it has (ghost flags arrive
  // with the halo), and the decision for a pair does not depend on which rank makes it.
  sph::ParticleSet& p = particles_;
  const auto failed = p.u8(p.col.failed);
  const bool any_failed = std::any_of(failed.begin(), failed.end(), [](std::uint8_t f) { return f != sph::Intact; });
  if (!any_failed) {
    pair_active_.clear();
  } else {
    sph::PairActivityInput in;
    in.position = p.f64(p.col.position);
    in.spacing = p.f64(p.col.spacing);
    in.failed = failed;
    in.list = &list_;
    in.visibility = model_.sph.failure_visibility;
    in.failed_carry_compression = !total_lagrangian() && sph::pair_form(model_.sph) != sph::PairForm::Fluid;
    sph::compute_pair_activity(in, pair_active_);
  }
}

bool Simulation::update_material_of_particle(std::size_t i, const double* L, double rho_new) {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  auto rho = p.f64(col.density), e = p.f64(col.internal_energy), pressure = p.f64(col.pressure);
  auto s = p.f64(col.stress_dev), eps_p = p.f64(col.plastic_strain), eps_rate = p.f64(col.plastic_strain_rate);
  auto T = p.f64(col.temperature), c = p.f64(col.sound_speed);
  auto damage = p.f64(col.damage), plastic_work = p.f64(col.plastic_work), critical_work = p.f64(col.critical_work);
  auto burn = p.f64(col.burn_fraction);
  auto failed = p.u8(col.failed);

  material::PointState st;
  st.density = rho[i];
  st.internal_energy = e[i];
  st.pressure = pressure[i];
  std::copy(&s[6 * i], &s[6 * i] + 6, st.stress_dev.begin());
  st.plastic_strain = eps_p[i];
  st.plastic_strain_rate = eps_rate[i];
  st.temperature = T[i];
  st.damage = {damage[i], plastic_work[i], critical_work[i]};
  st.burn_fraction = burn[i];
  st.failed = failed[i] != sph::Intact;
  const double spacing = p.f64(col.spacing)[i];
  const material::PointContext context{clock_.time, p.f64(col.lighting_time)[i], spacing, compatible_energy(),
                                       spacing};
  c[i] = material::update_material_point(materials_[p.i32(col.material)[i]], L, clock_.dt_prev, rho_new, context, st);
  rho[i] = st.density;
  e[i] = st.internal_energy;
  pressure[i] = st.pressure;
  std::copy(st.stress_dev.begin(), st.stress_dev.end(), &s[6 * i]);
  eps_p[i] = st.plastic_strain;
  eps_rate[i] = st.plastic_strain_rate;
  T[i] = st.temperature;
  damage[i] = st.damage.damage;
  plastic_work[i] = st.damage.plastic_work;
  critical_work[i] = st.damage.critical_work;
  burn[i] = st.burn_fraction;
  const material::MaterialModel& model = materials_[p.i32(col.material)[i]];
  if (failed[i] == sph::Removed ||
      (!model.has_strength() && rho_new < model_.sph.vacuum_density_ratio * model.rho0)) {
    failed[i] = sph::Removed;
    pressure[i] = 0.0;
  } else {
    failed[i] = st.failed ? sph::Failed : sph::Intact;
  }
  return rho_new > 0.0 && std::isfinite(e[i]);
}

void Simulation::check_material_state(bool sound) const {
  int local = sound ? 0 : 1, any = 0;
  MPI_Allreduce(&local, &any, 1, MPI_INT, MPI_LOR, comm_);
  if (any)
    throw NumericalError("non-positive or non-finite density/energy at step " + std::to_string(clock_.step) +
                         " (t = " + std::to_string(clock_.time) + " s): the time step is too large or the "
                         "model is unstable");
}

void Simulation::update_materials_for_particles() {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  const double dt = clock_.dt_prev;
  const auto L = p.f64(col.velocity_gradient);
  const auto mat = p.i32(col.material);
  const auto h0 = p.f64(col.initial_smoothing_length);
  const auto B = p.f64(col.gradient_correction);
  auto rho = p.f64(col.density), h = p.f64(col.smoothing_length), P = p.f64(col.pair_stress);
  const auto s = p.f64(col.stress_dev), pressure = p.f64(col.pressure);
  const sph::PairForm form = sph::pair_form(model_.sph);
  const deck::SphSettings& sph = model_.sph;

  bool sound = true;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double* Li = &L[9 * i];
    const double div = Li[0] + Li[4] + Li[8];
    // Continuity (3.3.13) drho/dt = -rho div v, integrated exactly for constant div v over the step
    // (second order like the midpoint rule, and positive however fast the material expands).
    const double rho_new = rho[i] * std::exp(-dt * div);
    switch (sph.h_update) {
      case deck::SmoothingUpdate::Divergence:  // (3.3.22) dh/dt = h div v / 3, integrated the same way
        h[i] *= std::exp(dt * div / 3.0);
        break;
      case deck::SmoothingUpdate::Density:  // (3.3.21), with the exponent's sign as in Benz: h ~ rho^(-1/3)
        h[i] = h0[i] * std::cbrt(materials_[mat[i]].rho0 / rho_new);
        break;
      case deck::SmoothingUpdate::Constant:
        break;
    }
    h[i] = std::clamp(h[i], sph.h_min_ratio * h0[i], sph.h_max_ratio * h0[i]);
    sound &= update_material_of_particle(i, Li, rho_new);
    sph::calc_pair_stress(form, &s[6 * i], pressure[i], rho[i], &B[6 * i], &P[9 * i]);
  }
  check_material_state(sound);
}

double Simulation::calc_time_step_for_particles() const {
  const sph::ParticleSet& p = particles_;
  const auto h = p.f64(p.col.smoothing_length), c = p.f64(p.col.sound_speed), mu = p.f64(p.col.signal_rate);
  const auto L = p.f64(p.col.velocity_gradient);
  const double cfl = model_.effective_cfl();
  double dt = std::numeric_limits<double>::max();
  const auto failed = p.u8(p.col.failed);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    // A removed particle is in no pair (its wall contacts have their own limit below); a failed one
    // still is, in compression.
    if (failed[i] == sph::Removed) continue;
    dt = std::min(dt, particle_time_step(cfl, h[i], c[i], mu[i], model_.sph.viscosity));
    // A particle's volume may change by at most about cfl per step: explosion products expanding
    // into vacuum otherwise outrun the CFL condition of their (falling) sound speed.
    const double div = std::abs(L[9 * i] + L[9 * i + 4] + L[9 * i + 8]);
    if (div > 0.0) dt = std::min(dt, cfl / div);
  }
  return dt;
}

}  // namespace hvi::driver
