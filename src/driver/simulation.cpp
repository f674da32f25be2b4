#include "hvi/driver/simulation.hpp"
#include "hvi/sph/pair_activity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hvi/core/error.hpp"
#include "hvi/core/timers.hpp"
#include "hvi/driver/particle_setup.hpp"
#include "hvi/io/checkpoint.hpp"
#include "hvi/material/material_point.hpp"
#include "hvi/sph/particle_rates.hpp"

namespace hvi::driver {

namespace {

double max_over_ranks(double local, MPI_Comm comm) {
  double global = 0.0;
  MPI_Allreduce(&local, &global, 1, MPI_DOUBLE, MPI_MAX, comm);
  return global;
}

// The absolute floor of the energy error's scale, as a fraction of sum m c0^2 over the model (the
// energy of its sound speed): far above the round-off of a model at rest (about 1e-16 of it), far
// below any energy an impact or a blast puts in, so a model at rest or one that receives its energy
// later is judged against its own size.
constexpr double kEnergyFloorFraction = 1e-9;

}  // namespace

Simulation::Simulation(const deck::Model& model, MPI_Comm comm, const std::string* checkpoint)
    : model_(model), comm_(comm), decomposition_(comm, model.run.rebalance_threshold) {
  MPI_Comm_rank(comm_, &rank_);
  for (const deck::Material& m : model_.materials) {
    materials_.push_back(material::MaterialModel::from_deck(m));
    const double c = material::longitudinal_sound_speed(materials_.back(), m.density, 0.0);
    wave_modulus_.push_back(m.density * c * c);
  }
  support_ = sph::kernel_support(model_.sph.kernel);
  if (checkpoint) {
    restore(*checkpoint);
    restored_ = true;
    contact_caps_known_ = true;
  } else {
    create_particles(model_, materials_, particles_, comm_);
    if (std::any_of(model_.bodies.begin(), model_.bodies.end(),
                    [](const deck::Body& b) { return b.method == deck::Method::Fem; }))
      fem_ = std::make_unique<FemDomain>(model_, materials_, comm_);
  }
  particles_present_ = global_particle_count() > 0;
  setup_particle_pairs();
  if (std::any_of(model_.contacts.begin(), model_.contacts.end(),
                  [](const deck::ContactPair& p) { return p.kind == deck::ContactKind::Tied; })) {
    // The ties of t = 0, or those of the checkpoint with their faces' ranks on this rank count.
    ties_ = std::make_unique<TieCoupling>(model_, comm_);
    if (checkpoint) {
      ties_->locate_segments(particles_, *fem_);
      if (rank_ == 0) ties_->set_released(restored_ties_released_);
    } else {
      tied_counts_ = ties_->tie_particles(particles_, *fem_);
    }
  }
  if (fem_ && std::any_of(model_.contacts.begin(), model_.contacts.end(),
                          [](const deck::ContactPair& p) { return p.segment_penalty(); })) {
    contact_ = std::make_unique<SegmentContact>(model_, comm_);
    contact_->set_time_step(ledger_.contact_time_step);
  }

  const auto h0 = particles_.f64(particles_.col.initial_smoothing_length);
  double h_max = 0.0;
  for (std::size_t i = 0; i < particles_.n_owned; ++i) h_max = std::max(h_max, h0[i]);
  skin_ = model_.sph.skin * max_over_ranks(h_max, comm_);

  find_energy_scales();
  if (!checkpoint) clock_.dt = std::min(estimate_time_step(), model_.run.end_time);
}

void Simulation::restore(const std::string& checkpoint) {
  const io::CheckpointMeta meta = io::read_checkpoint_meta(checkpoint, comm_);
  io::read_checkpoint_rows(checkpoint, comm_, particles_.table, particles_.n_owned);
  if (io::checkpoint_has_group(checkpoint, comm_, "mesh_elements"))
    fem_ = std::make_unique<FemDomain>(model_, materials_, comm_, checkpoint);
  clock_ = {meta.time, meta.step, meta.dt_prev, meta.dt};
  restored_ties_released_ = meta.ties_released;
  ledger_ = {meta.external_work,        meta.hourglass_energy, meta.contact_work,          meta.contact_time_step,
             meta.initial_total_energy, meta.energy_scale,     meta.body_hourglass_energy, meta.tie_work};
}

std::int64_t Simulation::ties_released() const {
  long long local = ties_ ? static_cast<long long>(ties_->released()) : 0, global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  return global;
}

std::int64_t Simulation::global_particle_count() const {
  long long local = static_cast<long long>(particles_.n_owned), global = 0;
  MPI_Allreduce(&local, &global, 1, MPI_LONG_LONG, MPI_SUM, comm_);
  return global;
}

double Simulation::estimate_time_step(bool at_rest) const {
  const sph::ParticleSet& p = particles_;
  const auto h = p.f64(p.col.smoothing_length);
  const auto rho = p.f64(p.col.density);
  const auto e = p.f64(p.col.internal_energy);
  const auto mat = p.i32(p.col.material);
  double dt = std::numeric_limits<double>::max();
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double c = material::longitudinal_sound_speed(materials_[mat[i]], rho[i], e[i]);
    dt = std::min(dt, particle_time_step(model_.effective_cfl(), h[i], c, 0.0, model_.sph.viscosity));
  }
  if (fem_) dt = std::min(dt, at_rest ? fem_->rest_time_step() : fem_->time_step());
  double global = 0.0;
  MPI_Allreduce(&dt, &global, 1, MPI_DOUBLE, MPI_MIN, comm_);
  return global;
}

void Simulation::rebuild() {
  sph::ParticleSet& p = particles_;
  const auto h_owned = p.f64(p.col.smoothing_length);
  double h_max = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) h_max = std::max(h_max, h_owned[i]);
  double radius = support_ * max_over_ranks(h_max, comm_) + skin_;
  // Total-Lagrangian bonds must stay within the halo however far they stretch.
  if (total_lagrangian()) radius = std::max(radius, max_over_ranks(longest_bond(), comm_) + skin_);
  // Fragment detection links particles up to eps apart, also across ranks.
  if (model_.fragments && model_.fragments->eps) radius = std::max(radius, *model_.fragments->eps + skin_);
  halo_radius_ = radius;

  decomposition_.rebuild(p.table, p.n_owned, p.col.position, radius, repartition_needed_);
  repartition_needed_ = false;
  if (total_lagrangian()) {
    rebuild_reference_list();
    // Bonds join a body's own particles; the contact candidates come from the current positions.
    if (!particle_pairs_.empty()) {
      sph::NeighbourList current;
      sph::build_neighbour_list(p.f64(p.col.position), p.f64(p.col.smoothing_length), p.id(), p.n_owned, support_,
                                skin_, current);
      sph::route_pairs(p.i32(p.col.body), pair_route_, static_cast<int>(model_.bodies.size()), current,
                       contact_list_);
    }
  } else {
    sph::build_neighbour_list(p.f64(p.col.position), p.f64(p.col.smoothing_length), p.id(), p.n_owned, support_,
                              skin_, list_);
    // Pairs of bodies in penalty contact (or none) leave the SPH sums, and so the kernel correction.
    if (routes_pairs())
      sph::route_pairs(p.i32(p.col.body), pair_route_, static_cast<int>(model_.bodies.size()), list_, contact_list_);
  }

  const auto x = p.f64(p.col.position);
  const auto h = p.f64(p.col.smoothing_length);
  auto x_build = p.f64(p.col.position_at_build);
  auto h_build = p.f64(p.col.smoothing_length_at_build);
  std::copy(x.begin(), x.begin() + 3 * p.n_owned, x_build.begin());
  std::copy(h.begin(), h.begin() + p.n_owned, h_build.begin());
  rebuild_needed_ = false;
  ++rebuilds_;
}

void Simulation::compute_forces() {
  // The pass at t^n: SPH sums and element forces, each from the state the last drift left.
  if (particles_present_) {
    if (total_lagrangian())
      compute_forces_total_lagrangian();
    else
      compute_forces_for_particles();
  }
  if (fem_) {
    ScopedPhase phase(Phase::Elements);
    fem_->compute_element_forces(clock_.dt_prev, clock_.time);
  }
  couple();
  decide_time_step();
}

void Simulation::decide_time_step() {
  StepLimits& limits = step_limits_;
  limits = {};
  if (particles_present_) limits.particles = calc_time_step_for_particles();
  if (fem_) limits.elements = fem_->time_step();
  limits.coupling = std::min(spring_step_limit(model_.effective_cfl(), wall_.stiffest_frequency),
                             spring_step_limit(model_.effective_cfl(), particle_contact_.stiffest_frequency));
  clock_.dt = driver::decide_time_step(limits, step_bound(clock_.dt_prev, clock_.dt), clock_.time, model_.run.end_time,
                               clock_.step, comm_);
}

std::vector<deck::ContactPair> Simulation::contact_pairs() const {
  std::vector<deck::ContactPair> pairs;
  for (const deck::ContactPair& pair : model_.contacts)
    if (pair.kind == deck::ContactKind::Penalty) pairs.push_back(pair);
  return pairs;
}

void Simulation::setup_particle_pairs() {
  const int bodies = static_cast<int>(model_.bodies.size());
  pair_route_.assign(static_cast<std::size_t>(bodies) * bodies, sph::PairRoute::Keep);
  particle_pair_of_.assign(static_cast<std::size_t>(bodies) * bodies, -1);
  for (const deck::ContactPair& pair : model_.contacts) {
    if (!pair.particles_only || pair.first == pair.second) continue;
    sph::PairRoute route = sph::PairRoute::Keep;
    if (pair.kind == deck::ContactKind::None) {
      route = sph::PairRoute::Drop;
      drops_pairs_ = true;
    } else if (pair.kind == deck::ContactKind::Penalty) {
      route = sph::PairRoute::Move;
      const int index = static_cast<int>(particle_pairs_.size());
      particle_pairs_.push_back(pair);
      particle_pair_of_[pair.first * bodies + pair.second] = particle_pair_of_[pair.second * bodies + pair.first] =
          index;
    }
    pair_route_[pair.first * bodies + pair.second] = pair_route_[pair.second * bodies + pair.first] = route;
  }
}

PointSet Simulation::particle_points() {
  sph::ParticleSet& p = particles_;
  const sph::ParticleColumns& col = p.col;
  velocity_at_step_.resize(3 * p.n_owned);
  PointSet points;
  points.n = p.n_owned;
  points.position = p.f64(col.position);
  points.velocity = p.f64(col.velocity);
  points.velocity_at_step = velocity_at_step_;
  points.mass = p.f64(col.mass);
  points.acceleration = p.f64(col.acceleration);
  points.wall_force = wall_force_;
  points.coupling_force = coupling_force_;
  points.fix_mask = p.u8(col.fix_mask);
  points.fix_velocity = p.f64(col.fix_velocity);
  points.body = p.i32(col.body);
  points.failed = p.u8(col.failed);
  if (ties_) {
    TieCoupling::tied_rows(p, tied_rows_);
    points.follows = tied_rows_;
  }
  points.internal_energy = p.f64(col.internal_energy);
  points.heating_rate = p.f64(col.heating_rate);
  return points;
}

void Simulation::kick(bool final) {
  ScopedPhase phase(Phase::Integrate);
  // The kick from v^{n-1/2} to v^{n+1/2} in two halves, [t^{n-1/2}, t^n] and [t^n, t^{n+1/2}], so
  // that everything reported at t^n (velocity, kinetic and internal energy, external work) is the
  // state at t^n, whether or not the run goes on (final: only the first half, nothing is advanced).
  const double first = 0.5 * clock_.dt_prev, second = final ? 0.0 : 0.5 * clock_.dt;
  const std::size_t bodies = model_.bodies.size();
  StepSums sums(bodies);
  if (ties_) sums.ties_released = static_cast<double>(ties_->released());
  sums.wall_energy = wall_.contact_energy;
  sums.wall_friction_power = wall_.friction_power;
  kick_particles(first, second, final, sums);
  if (fem_) {
    kick_points(fem_->node_points(), first, second, final, sums);
    fem_->add_element_sums(sums);
  }
  sums.sum_over_ranks(comm_);

  const double work_to_step = sums.constraint_work_to_step + sums.wall_friction_power * first;
  const double work_after_step = sums.constraint_work_after_step + sums.wall_friction_power * second;
  totals_.kinetic = sums.kinetic;
  totals_.internal = sums.internal;
  // Contact energy: the walls' stored penalty energy, and what the coupling's penalty forces have
  // taken out of the motion (stored in the springs, or damped).
  totals_.contact = sums.wall_energy - (ledger_.contact_work + sums.contact_work_to_step);
  if (!final) ledger_.contact_work += sums.contact_work_to_step + sums.contact_work_after_step;
  totals_.momentum = sums.momentum;
  totals_.angular_momentum = sums.angular_momentum;
  totals_.mass = sums.mass;
  totals_.external_work = ledger_.external_work + work_to_step;
  if (!final) ledger_.external_work += work_to_step + work_after_step;
  // The pass at t^n did the hourglass work of the step that ended at t^n: it belongs to t^n.
  ledger_.hourglass_energy += sums.hourglass_work;
  totals_.hourglass = ledger_.hourglass_energy;
  ledger_.body_hourglass.resize(bodies, 0.0);
  totals_.body_kinetic.resize(bodies);
  totals_.body_internal.resize(bodies);
  for (std::size_t b = 0; b < bodies; ++b) {
    totals_.body_kinetic[b] = sums.body[b].kinetic;
    totals_.body_internal[b] = sums.body[b].internal;
    ledger_.body_hourglass[b] += sums.body[b].hourglass_work;
  }
  totals_.body_hourglass = ledger_.body_hourglass;
  totals_.bodies = sums.body;
  totals_.eroded_mass = sums.eroded_mass;
  totals_.eroded_energy = sums.eroded_energy;
  totals_.eroded_elements.total = std::llround(sums.eroded_count);
  for (int bit = 0; bit < 4; ++bit) totals_.eroded_elements.by_reason[bit] = std::llround(sums.eroded_by_reason[bit]);
  totals_.tie_work = ledger_.tie_work + sums.tie_work_to_step;
  if (!final) ledger_.tie_work += sums.tie_work_to_step + sums.tie_work_after_step;
  totals_.ties_released = std::llround(sums.ties_released);
  totals_.tie_force.assign(ties_ ? ties_->pairs().size() : 0, {0, 0, 0});
  if (ties_ && !totals_.tie_force.empty()) {
    totals_.tie_force = ties_->pair_force();
    MPI_Allreduce(MPI_IN_PLACE, totals_.tie_force.data(), static_cast<int>(3 * totals_.tie_force.size()), MPI_DOUBLE,
                  MPI_SUM, comm_);
  }
  totals_.total = totals_.kinetic + totals_.internal + totals_.contact + totals_.hourglass + totals_.eroded_energy -
                  totals_.external_work;
  totals_.wall_force.resize(wall_.normal_force.size());
  if (!wall_.normal_force.empty())
    MPI_Allreduce(wall_.normal_force.data(), totals_.wall_force.data(), static_cast<int>(wall_.normal_force.size()),
                  MPI_DOUBLE, MPI_SUM, comm_);
  // The penalty pairs' forces in deck order: segment pairs from the segment contact, particle pairs
  // from the particle contact (each keeps its pairs in deck order).
  totals_.pair_force.clear();
  std::size_t segment = 0, particle = 0;
  for (const deck::ContactPair& pair : model_.contacts) {
    if (pair.segment_penalty()) totals_.pair_force.push_back(contact_->pair_force()[segment++]);
    if (pair.particle_penalty())
      totals_.pair_force.push_back(particle_contact_.pair_force.empty() ? std::array<double, 3>{0, 0, 0}
                                                                        : particle_contact_.pair_force[particle++]);
  }
  if (!totals_.pair_force.empty())
    MPI_Allreduce(MPI_IN_PLACE, totals_.pair_force.data(), static_cast<int>(3 * totals_.pair_force.size()),
                  MPI_DOUBLE, MPI_SUM, comm_);
  if (clock_.step == 0 && ledger_.scale == 0.0) ledger_.initial_total = totals_.total;
  ledger_.scale = std::max({ledger_.scale, energy_floor_, prescribed_energy_, std::abs(ledger_.initial_total),
                            totals_.kinetic, std::abs(totals_.internal), std::abs(totals_.external_work),
                            totals_.hourglass});
  totals_.energy_error = (totals_.total - ledger_.initial_total) / ledger_.scale;
}

std::vector<BodyTotals> Simulation::body_totals() const {
  std::vector<BodyTotals> totals(totals_.bodies.size());
  for (std::size_t b = 0; b < totals.size(); ++b) {
    const BodySums& s = totals_.bodies[b];
    // Mass-averaged velocity of the unfailed points (all of them when every particle failed).
    for (int c = 0; c < 3; ++c) {
      totals[b].contact_force[c] = s.contact_force[c];
      totals[b].velocity[c] = s.unfailed_mass > 0.0 ? s.unfailed_momentum[c] / s.unfailed_mass
                              : s.mass > 0.0        ? s.momentum[c] / s.mass
                                                    : 0.0;
    }
  }
  return totals;
}

void Simulation::drift() {
  ScopedPhase phase(Phase::Integrate);
  const double dt = clock_.dt;
  bool finite = drift_points(particle_points(), dt);
  if (fem_) finite &= drift_points(fem_->node_points(), dt);
  if (ties_) {
    fem_->refresh_ghost_positions();
    ties_->follow(particles_, *fem_, dt);
  }

  // How far the particles have moved since the lists were built. A removed particle is in no pair,
  // so how far it has flown does not make the lists stale (products expanded into vacuum move at
  // km/s and otherwise force a rebuild every step). Fragment detection that links failed particles
  // needs them among the ghosts, though.
  sph::ParticleSet& p = particles_;
  const auto x = p.f64(p.col.position), x_build = p.f64(p.col.position_at_build);
  const auto h = p.f64(p.col.smoothing_length), h_build = p.f64(p.col.smoothing_length_at_build);
  const bool failed_count = model_.fragments && !model_.fragments->skip_failed;
  const auto failed = p.u8(p.col.failed);
  double displacement2 = 0.0, h_growth = 0.0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c) {
      const double d = x[3 * i + c] - x_build[3 * i + c];
      d2 += d * d;
    }
    if (failed[i] != sph::Removed || failed_count) displacement2 = std::max(displacement2, d2);
    // Total-Lagrangian bonds come from the reference configuration: h does not move them.
    if (!total_lagrangian()) h_growth = std::max(h_growth, h[i] - h_build[i]);
  }
  // One reduction for the step: max of (displacement, h growth, failure flag).
  double local[3] = {std::sqrt(displacement2), h_growth, finite ? 0.0 : 1.0};
  MPI_Allreduce(MPI_IN_PLACE, local, 3, MPI_DOUBLE, MPI_MAX, comm_);
  if (local[2] > 0.0)
    throw NumericalError("non-finite particle or node positions at step " + std::to_string(clock_.step) +
                         " (t = " + std::to_string(clock_.time) + " s)");
  rebuild_needed_ = particles_present_ && sph::needs_rebuild(list_, local[0], local[1]);

  clock_.time += dt;
  clock_.step += 1;
  clock_.dt_prev = dt;
}

void Simulation::find_energy_scales() {
  // sum m c0^2 and sum 1/2 m v_set^2 over the particles and the nodes (with their body's material).
  double local[2] = {0.0, 0.0};
  const sph::ParticleSet& p = particles_;
  const auto add = [&](std::span<const double> mass, std::span<const std::int32_t> material,
                       std::span<const std::uint8_t> mask, std::span<const double> v_set, std::size_t n) {
    for (std::size_t i = 0; i < n; ++i) {
      local[0] += mass[i] * wave_modulus_[material[i]] / model_.materials[material[i]].density;
      for (int c = 0; c < 3; ++c)
        if (mask[i] & (1u << c)) local[1] += 0.5 * mass[i] * v_set[3 * i + c] * v_set[3 * i + c];
    }
  };
  add(p.f64(p.col.mass), p.i32(p.col.material), p.u8(p.col.fix_mask), p.f64(p.col.fix_velocity), p.n_owned);
  if (fem_) {
    const fem::NodeSet& nodes = fem_->nodes();
    const fem::NodeColumns& col = nodes.col;
    add(nodes.f64(col.mass), nodes.i32(col.material), nodes.u8(col.fix_mask), nodes.f64(col.fix_velocity),
        nodes.n_owned);
  }
  MPI_Allreduce(MPI_IN_PLACE, local, 2, MPI_DOUBLE, MPI_SUM, comm_);
  energy_floor_ = kEnergyFloorFraction * local[0];
  prescribed_energy_ = local[1];
}

}  // namespace hvi::driver
