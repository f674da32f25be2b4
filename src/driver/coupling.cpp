// Simulation: the coupling phase of a step (simulation.hpp, docs/design.md "One coupled step").
// After the pass at t^n has its SPH accelerations and element forces, everything that couples
// points to walls and to each other is evaluated here, each pair on the rank of its slave: rigid
// walls, and the penalty contact of FE surface nodes and SPH particles with FE segments. The
// results are forces on the owned points, which the kick applies.
#include <algorithm>
#include <cmath>

#include "hvi/core/timers.hpp"
#include "hvi/driver/simulation.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace hvi::driver {

namespace {

// The walls' result over particles and nodes together.
void add_wall_result(contact::WallResult& into, const contact::WallResult& more) {
  into.contact_energy += more.contact_energy;
  into.friction_power += more.friction_power;
  into.stiffest_frequency = std::max(into.stiffest_frequency, more.stiffest_frequency);
  into.normal_force.resize(std::max(into.normal_force.size(), more.normal_force.size()), 0.0);
  for (std::size_t w = 0; w < more.normal_force.size(); ++w) into.normal_force[w] += more.normal_force[w];
}

}  // namespace

void Simulation::couple() {
  ScopedPhase phase(Phase::Contact);
  coupling_force_.assign(3 * particles_.n_owned, 0.0);
  calc_wall_forces();
  if (fem_ && !model_.walls.empty())
    add_wall_result(wall_, fem_->calc_wall_forces(wave_modulus_, longest_kick(), step_bound(clock_.dt_prev, clock_.dt)));
  if (!particle_pairs_.empty()) calc_particle_contact_forces();
  if (contact_) calc_segment_contact_forces();
  if (ties_) transfer_tie_loads();
  initial_contacts_recorded_ = true;
}

std::vector<PairPenetration> Simulation::initial_penetrations() const {
  std::vector<PairPenetration> found;
  if (!initial_contacts_recorded_ || restored_) return found;
  const auto same = [](const deck::ContactPair& a, const deck::ContactPair& b) {
    return a.first == b.first && a.second == b.second;
  };
  for (const deck::ContactPair& pair : contact_pairs()) {
    PairPenetration local;
    for (std::size_t k = 0; k < particle_pairs_.size() && k < initial_particle_overlap_.size(); ++k)
      if (same(particle_pairs_[k], pair))
        local = {initial_particle_overlap_[k].count, initial_particle_overlap_[k].depth, initial_particle_overlap_[k].close};
    if (contact_)
      for (std::size_t k = 0; k < contact_->pairs().size() && k < initial_segment_penetration_.size(); ++k)
        if (same(contact_->pairs()[k], pair)) local = initial_segment_penetration_[k];
    long long counts[2] = {local.count, local.close}, totals[2] = {0, 0};
    double depth = 0.0;
    MPI_Allreduce(counts, totals, 2, MPI_LONG_LONG, MPI_SUM, comm_);
    MPI_Allreduce(&local.depth, &depth, 1, MPI_DOUBLE, MPI_MAX, comm_);
    found.push_back({totals[0], depth, totals[1]});
  }
  return found;
}

void Simulation::transfer_tie_loads() {
  // A tied particle's whole force: its SPH acceleration, walls and contact (thesis 4.3: "the nodal
  // force and nodal mass of each slave node are distributed to the master nodes").
  const sph::ParticleSet& p = particles_;
  const auto mass = p.f64(p.col.mass), acc = p.f64(p.col.acceleration);
  particle_force_.resize(3 * p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    for (int c = 0; c < 3; ++c) {
      const std::size_t k = 3 * i + c;
      particle_force_[k] = mass[i] * acc[k] + wall_force_[k] + coupling_force_[k];
    }
  ties_->transfer(p, particle_force_, *fem_);
}

void Simulation::calc_particle_contact_forces() {
  const sph::ParticleSet& p = particles_;
  contact::ParticleContactInput in;
  in.position = p.f64(p.col.position);
  in.velocity = p.f64(p.col.velocity);
  in.mass = p.f64(p.col.mass);
  in.spacing = p.f64(p.col.spacing);
  in.smoothing_length = p.f64(p.col.smoothing_length);
  in.density = p.f64(p.col.density);
  in.body = p.i32(p.col.body);
  in.material = p.i32(p.col.material);
  in.failed = p.u8(p.col.failed);
  in.wave_modulus = wave_modulus_;
  in.cap = p.f64(p.col.pair_contact_cap);
  in.n_owned = p.n_owned;
  in.list = &contact_list_;
  in.pair_of = particle_pair_of_;
  in.bodies = static_cast<int>(model_.bodies.size());
  in.pairs = particle_pairs_;
  in.dt_kick = longest_kick();
  particle_contact_force_.assign(3 * p.n_total(), 0.0);
  if (contact_list_.rows() != p.n_total()) {  // no list yet: no SPH pass ran
    particle_contact_ = {};
    return;
  }
  if (!contact_caps_known_) {
    // t = 0 (a restart brings them in the checkpoint): bodies placed within the contact distance
    // of each other start in contact without force. Every rank's owned values go to the ghosts
    // before any pair uses them, so both sides of a pair see the same distance.
    contact::cap_particle_contact_radii(in, particles_.f64(p.col.pair_contact_cap));
    initial_particle_overlap_ = contact::find_particle_overlaps(in);
    decomposition_.halo().bcast(particles_.table, {p.col.pair_contact_cap});
    contact_caps_known_ = true;
  }
  particle_contact_ = contact::calc_particle_contact_forces(in, particle_contact_force_);
  for (std::size_t k = 0; k < 3 * p.n_owned; ++k) coupling_force_[k] += particle_contact_force_[k];
}

void Simulation::calc_wall_forces() {
  sph::ParticleSet& p = particles_;
  wall_force_.assign(3 * p.n_owned, 0.0);
  if (model_.walls.empty()) {
    wall_ = {};
    return;
  }
  contact::WallInput in;
  in.position = p.f64(p.col.position);
  in.velocity = p.f64(p.col.velocity);
  in.mass = p.f64(p.col.mass);
  in.spacing = p.f64(p.col.spacing);
  in.contact_radius = p.f64(p.col.contact_radius);
  in.material = p.i32(p.col.material);
  in.wave_modulus = wave_modulus_;
  in.n = p.n_owned;
  in.dt_kick = longest_kick();
  in.next_step = step_bound(clock_.dt_prev, clock_.dt);
  wall_ = contact::calc_wall_forces_for_particles(model_.walls, in, wall_force_);
}

void Simulation::calc_segment_contact_forces() {
  // The stiffness of 4.2.8 follows the step that the force at t^n acts over.
  contact_->follow_time_step(clock_.dt_prev > 0.0 ? clock_.dt_prev : clock_.dt);
  ledger_.contact_time_step = contact_->time_step();
  fem_->contact_segments(segments_, corner_rows_);
  fem_->contact_slaves(slaves_, slave_rows_);
  const std::size_t node_slaves = slaves_.size();
  // The particles of SPH bodies in contact with an FE body, each with half its spacing as its radius
  // (as on a wall); failed ones too (contact is compression only), not those removed in vacuum.
  std::vector<std::uint8_t> slave_body(model_.bodies.size(), 0);
  for (const deck::ContactPair& pair : contact_->pairs())
    for (const int b : {pair.first, pair.second})
      if (model_.bodies[b].method == deck::Method::Sph) slave_body[b] = 1;
  const sph::ParticleSet& p = particles_;
  const auto x = p.f64(p.col.position), v = p.f64(p.col.velocity), m = p.f64(p.col.mass);
  const auto spacing = p.f64(p.col.spacing), depth = p.f64(p.col.contact_depth);
  const auto stick = p.f64(p.col.contact_stick);
  const auto body = p.i32(p.col.body);
  const auto failed = p.u8(p.col.failed);
  const auto id = p.table.get<std::uint64_t>(p.col.id);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (!slave_body[body[i]] || failed[i] == sph::Removed) continue;
    contact::Slave slave;
    slave.id = static_cast<std::int64_t>(id[i]);
    slave.body = body[i];
    for (int c = 0; c < 3; ++c) {
      slave.x[c] = x[3 * i + c];
      slave.v[c] = v[3 * i + c];
    }
    slave.mass = m[i];
    slave.radius = 0.5 * spacing[i];
    slave.engaged_depth = depth[i];
    for (int c = 0; c < 3; ++c) slave.stick[c] = stick[3 * i + c];
    slaves_.push_back(slave);
    slave_rows_.push_back(static_cast<std::int32_t>(i));
  }
  contact_->compute(slaves_, segments_, slave_force_, reactions_, slave_depth_, slave_stick_);
  if (!initial_contacts_recorded_) initial_segment_penetration_ = contact_->pair_penetration();
  // Each slave's engaged depth and stick for the next step; a node or particle that is no slave now
  // (not on the surface, removed) is out of contact.
  std::span<double> node_depth = fem_->contact_depth(), particle_depth = particles_.f64(p.col.contact_depth);
  std::span<double> node_stick = fem_->contact_stick(), particle_stick = particles_.f64(p.col.contact_stick);
  for (std::span<double> column : {node_depth, particle_depth, node_stick, particle_stick})
    std::fill(column.begin(), column.end(), 0.0);
  for (std::size_t k = 0; k < slaves_.size(); ++k) {
    const bool node = k < node_slaves;
    (node ? node_depth : particle_depth)[slave_rows_[k]] = slave_depth_[k];
    for (int c = 0; c < 3; ++c) (node ? node_stick : particle_stick)[3 * slave_rows_[k] + c] = slave_stick_[3 * k + c];
  }

  // A particle takes its one force; a node the sum of its own and its faces' reactions, in an
  // order that does not depend on the partition.
  contact_terms_.clear();
  for (std::size_t k = 0; k < slaves_.size(); ++k) {
    const double* f = &slave_force_[3 * k];
    if (k >= node_slaves) {
      for (int c = 0; c < 3; ++c) coupling_force_[3 * slave_rows_[k] + c] += f[c];
    } else if (f[0] != 0.0 || f[1] != 0.0 || f[2] != 0.0) {
      contact_terms_.push_back({slave_rows_[k], slave_key(slaves_[k]), {f[0], f[1], f[2]}});
    }
  }
  for (const SegmentReaction& r : reactions_)
    for (int k = 0; k < 4; ++k)
      contact_terms_.push_back({corner_rows_[4 * r.segment + k], r.slave_key,
                                {r.force[3 * k], r.force[3 * k + 1], r.force[3 * k + 2]}});
  fem_->set_contact_forces(contact_terms_);
}

}  // namespace hvi::driver
