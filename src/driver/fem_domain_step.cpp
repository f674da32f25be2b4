// FemDomain: the phases of one time step (fem_domain.hpp, simulation.hpp).
#include <algorithm>
#include <cmath>

#include "hvi/driver/fem_domain.hpp"
#include "hvi/fem/element_forces.hpp"

namespace hvi::driver {

void FemDomain::compute_element_forces(double dt_prev, double time) {
  const fem::NodeColumns& col = nodes_.col;
  halo_.bcast(nodes_.table, {col.position, col.velocity});
  auto force = nodes_.f64(col.force), contact = nodes_.f64(col.coupling_force);
  std::fill(force.begin(), force.end(), 0.0);
  std::fill(contact.begin(), contact.end(), 0.0);
  fem::ElementForceInput in;
  in.node_position = nodes_.f64(col.position);
  in.node_velocity = nodes_.f64(col.velocity);
  in.dt = dt_prev;
  in.time = time;
  in.materials = materials_;
  in.settings = model_.fem;
  in.body_settings = body_settings_;
  in.erosion = {model_.fem.erode_failed, model_.fem.erosion_plastic_strain, model_.fem.erosion_time_step};
  in.first = 0;
  in.last = elements_.n_owned;
  body_hourglass_work_.assign(model_.bodies.size(), 0.0);
  in.body_hourglass_work = body_hourglass_work_;
  const auto energy = elements_.f64(elements_.col.internal_energy);
  const auto eroded = elements_.u8(elements_.col.eroded);
  energy_before_.assign(energy.begin(), energy.end());
  eroded_before_.assign(eroded.begin(), eroded.end());
  interface_force_.resize(3 * corner_sum_.interface_corners());
  in.corner_slot = corner_sum_.corner_slots();
  in.interface_force = interface_force_;
  const fem::ElementForceResult result = fem::calc_forces_for_elements(in, elements_, force);
  corner_sum_.finish(interface_force_, 3, force.first(3 * nodes_.n_owned));
  std::vector<std::int64_t> eroded_now;
  if (result.newly_eroded > 0) eroded_now = book_newly_eroded();
  if (has_contact_) hear_of_erosion(eroded_now);
  element_time_step_ = result.min_time_step;
  hourglass_work_ = result.hourglass_work;
}

contact::WallResult FemDomain::calc_wall_forces(std::span<const double> wave_modulus, double dt_kick,
                                                 double next_step) {
  const fem::NodeColumns& col = nodes_.col;
  const std::size_t n = nodes_.n_owned;
  const auto body = nodes_.i32(col.body);
  std::vector<double> spacing(n), radius(n, 0.0);
  for (std::size_t i = 0; i < n; ++i) spacing[i] = model_.bodies[body[i]].spacing;
  contact::WallInput in;
  in.position = nodes_.f64(col.position);
  in.velocity = nodes_.f64(col.velocity);
  in.mass = nodes_.f64(col.mass);
  in.spacing = spacing;
  in.contact_radius = radius;
  in.material = nodes_.i32(col.material);
  in.wave_modulus = wave_modulus;
  in.n = n;
  in.dt_kick = dt_kick;
  in.next_step = next_step;
  wall_force_.assign(3 * n, 0.0);
  return contact::calc_wall_forces_for_particles(model_.walls, in, wall_force_);
}

std::vector<std::int64_t> FemDomain::book_newly_eroded() {
  // An element eroded by this pass has updated its energy over the step with the trapezoid of its
  // last and new stresses, e^n = e^{n-1} + (W^{n-1} + W^n)/2 per unit mass, but its new forces are
  // never applied: the nodes' kinetic energy sees only W^{n-1}/2. Its frozen energy is therefore
  // taken at mid-step, (e^{n-1} + e^n)/2, which is e^{n-1} + W^{n-1}/2 when the two works are equal;
  // with e^n the books would gain W^n/2 per eroded element (tests/mpi/fem_erosion_energy.cpp: an
  // energy error of 2.8 % with e^n, 0.5 % with the mid-step value).
  const auto eroded = elements_.u8(elements_.col.eroded);
  const auto id = elements_.id();
  auto energy = elements_.f64(elements_.col.internal_energy);
  const int P = elements_.points();
  std::vector<std::int64_t> ids;
  for (std::size_t e = 0; e < elements_.n_owned; ++e)
    if (eroded[e] && !eroded_before_[e]) {
      ids.push_back(static_cast<std::int64_t>(id[e]));
      for (int g = 0; g < P; ++g) {
        const std::size_t k = static_cast<std::size_t>(P) * e + g;
        energy[k] = 0.5 * (energy_before_[k] + energy[k]);
      }
    }
  return ids;
}

PointSet FemDomain::node_points() {
  const fem::NodeColumns& col = nodes_.col;
  const std::size_t n = nodes_.n_owned;
  velocity_at_step_.resize(3 * n);
  PointSet p;
  p.n = n;
  p.position = nodes_.f64(col.position);
  p.velocity = nodes_.f64(col.velocity);
  p.velocity_at_step = velocity_at_step_;
  p.mass = nodes_.f64(col.mass);
  p.tied_mass = nodes_.f64(col.tied_mass);
  p.tied_body = nodes_.i32(col.tied_body);
  p.force = nodes_.f64(col.force);
  p.wall_force = wall_force_;
  p.coupling_force = nodes_.f64(col.coupling_force);
  if (has_ties_) p.tie_force = nodes_.f64(col.tie_force);
  p.fix_mask = nodes_.u8(col.fix_mask);
  p.fix_velocity = nodes_.f64(col.fix_velocity);
  p.body = nodes_.i32(col.body);
  return p;
}

void FemDomain::add_element_sums(StepSums& sums) const {
  // Element energies at t^n: the pass has brought them there. An eroded element keeps its last
  // internal energy (and its mass stays on its nodes): booked apart, so the total stays whole.
  const auto emass = elements_.f64(elements_.col.mass), e = elements_.f64(elements_.col.internal_energy);
  const auto eroded = elements_.u8(elements_.col.eroded);
  const auto element_body = elements_.i32(elements_.col.body);
  const int P = elements_.points();
  for (std::size_t i = 0; i < elements_.n_owned; ++i) {
    double me = 0.0;
    for (int g = 0; g < P; ++g) me += emass[i] / P * e[P * i + g];
    if (eroded[i]) {
      sums.eroded_mass += emass[i];
      sums.eroded_energy += me;
      sums.eroded_count += 1.0;
      for (int bit = 0; bit < 4; ++bit)
        if (eroded[i] & (1u << bit)) sums.eroded_by_reason[bit] += 1.0;
    } else {
      sums.internal += me;
      sums.body[element_body[i]].internal += me;
    }
  }
  sums.hourglass_work += hourglass_work_;
  for (std::size_t b = 0; b < body_hourglass_work_.size(); ++b) sums.body[b].hourglass_work += body_hourglass_work_[b];
}

double FemDomain::time_step() const { return cfl_ * element_time_step_; }

}  // namespace hvi::driver
