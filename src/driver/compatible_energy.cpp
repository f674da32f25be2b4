// Simulation: the particles' kick, and with [sph] energy = "compatible" their internal energy from
// the work of the pair forces over the kick (sph/pair_work.hpp; docs/design.md "The ledger").
#include "hvi/driver/simulation.hpp"
#include "hvi/sph/pair_work.hpp"

namespace hvi::driver {

void Simulation::kick_particles(double first, double second, bool final, StepSums& sums) {
  PointSet points = particle_points();
  // Every rank takes the same branch (the halo exchange below is collective), also one that owns
  // no particle.
  if (!compatible_energy() || !particles_present_) {
    kick_points(points, first, second, final, sums);
    return;
  }
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  const std::size_t n = p.n_owned;
  const auto v = p.f64(col.velocity);
  auto kv = p.f64(col.kick_velocity);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) kv[6 * i + c] = v[3 * i + c];  // v^{n-1/2}, before the kick
  // The kick books no internal energy here: it is known only once every particle's kick is.
  points.internal_energy = {};
  points.heating_rate = {};
  kick_points(points, first, second, final, sums);
  for (std::size_t i = 0; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      const double v_old = kv[6 * i + c], v_step = velocity_at_step_[3 * i + c];
      const double v_new = final ? v_step : v[3 * i + c];
      kv[6 * i + c] = 0.5 * (v_old + v_step);
      kv[6 * i + 3 + c] = 0.5 * (v_step + v_new);
    }
  decomposition_.halo().bcast(p.table, {col.kick_velocity});

  sph::PairWorkInput in;
  in.kinematics.position = p.f64(col.position);
  in.kinematics.mass = p.f64(col.mass);
  in.kinematics.density = p.f64(col.density);
  in.kinematics.n_owned = n;
  in.kinematics.list = &list_;
  in.kinematics.pair_active = pair_active_;
  in.pair_stress = p.f64(col.pair_stress);
  in.pair_viscosity = pair_viscosity_;
  in.pair_gradient = pair_gradient_;
  in.kick_velocity = kv;
  const std::size_t rows = p.n_total();
  pair_work_.resize(2 * rows);
  const std::span<double> work_first(pair_work_.data(), rows), work_second(pair_work_.data() + rows, rows);
  sph::calc_pair_work_for_particles(sph::pair_form(model_.sph), in, first, second, {work_first, work_second});

  const auto mass = p.f64(col.mass);
  const auto body = p.i32(col.body);
  auto e = p.f64(col.internal_energy);
  for (std::size_t i = 0; i < n; ++i) {
    const double internal = mass[i] * (e[i] + work_first[i]);  // at t^n
    sums.internal += internal;
    sums.body[body[i]].internal += internal;
    if (!final) e[i] += work_first[i] + work_second[i];
  }
}

}  // namespace hvi::driver
