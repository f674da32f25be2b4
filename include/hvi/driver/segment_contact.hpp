#pragma once
// Penalty contact across ranks (docs/deck.md [[contact]], thesis 4.2.2): the slaves of a rank (its owned
// FE surface nodes and SPH particles) meet the segments of every rank within reach.
//
// Each step: every rank publishes the box around its slaves; every rank sends each of its segments
// to the ranks whose box the segment's reach overlaps; the slave's rank finds its contacts
// (contact/node_to_segment.hpp) and sends the segment reactions back to the segment's rank. Each
// contact is therefore evaluated exactly once, on the rank of its slave, whatever the rank count.
// Each reaction carries its slave's key, so that a node's sum can be taken in key order on any
// partition (FemDomain::set_contact_forces).
#include <mpi.h>

#include <array>
#include <span>
#include <vector>

#include "hvi/contact/node_to_segment.hpp"
#include "hvi/deck/model.hpp"

namespace hvi::driver {

// The reaction of one contact on the 4 corners of a segment of this rank: the segment's index, the
// key of the slave that pressed on it (slave_key) and the corner forces.
struct SegmentReaction {
  std::int64_t segment = 0;
  std::int64_t slave_key = 0;
  double force[12]{};
};

// A slave's place in the order of a node's contact sum: FE nodes (2 id) and particles (2 id + 1)
// never share a key, and a slave presses on one segment, so on each corner once.
inline std::int64_t slave_key(const contact::Slave& slave) {
  return slave.node_id >= 0 ? 2 * slave.node_id : 2 * slave.id + 1;
}

// Slaves found behind a pair's faces by a compute(): how many went deeper than overlap_threshold,
// and the deepest geometric penetration -gap (m). At t = 0 this is the initial penetration of the
// bodies (driver/setup_checks.hpp). `close`: particles of a particle pair that start within the
// contact distance of the other body, outside it (contact::ParticleOverlap); 0 for segment pairs.
struct PairPenetration {
  std::int64_t count = 0;
  double depth = 0.0;
  std::int64_t close = 0;
};
// An FE node deeper than a hundredth of the face's element depth (round-off and faceting stay far
// below); a particle whose half-spacing sphere reaches deeper than half its radius (a particle
// sits half a spacing inside its body's surface, so the bodies then overlap by a quarter spacing).
inline double overlap_threshold(const contact::Slave& slave, const contact::Segment& segment) {
  return slave.radius > 0.0 ? 0.5 * slave.radius : 0.01 * segment.depth;
}

class SegmentContact {
 public:
  SegmentContact(const deck::Model& model, MPI_Comm comm);

  // The contact time step dt_c of 4.2.8: the first step, then raised to the current step whenever
  // that grows by more than 5 % over it (never lowered: a smaller step with the same stiffness is
  // only more stable). Checkpointed. dt is also the step the friction's sliding is taken over.
  void follow_time_step(double dt);
  double time_step() const { return dt_c_; }
  void set_time_step(double dt_c) { dt_c_ = dt_c; }

  // Collective. Penalty forces at t^n: slave_force [3 slaves] on this rank's slaves, and the
  // reactions on this rank's segments (from contacts found on any rank, in no particular order);
  // slave_depth [slaves] and slave_stick [3 slaves]: each slave's engaged_depth and stick for the
  // next step (0 out of contact). All four are overwritten.
  void compute(std::span<const contact::Slave> slaves, std::span<const contact::Segment> segments,
               std::vector<double>& slave_force, std::vector<SegmentReaction>& reactions,
               std::vector<double>& slave_depth, std::vector<double>& slave_stick);

  // The enabled pairs, and per pair the force on its first body from its second (N) found by this
  // rank's last compute(); sum over ranks for the total.
  const std::vector<deck::ContactPair>& pairs() const { return pairs_; }
  const std::vector<std::array<double, 3>>& pair_force() const { return pair_force_; }
  // Per pair, this rank's slaves behind its faces at the last compute(); reduce over ranks.
  const std::vector<PairPenetration>& pair_penetration() const { return pair_penetration_; }

 private:
  int pair_of(int a, int b) const { return pair_index_[a * bodies_ + b]; }

  MPI_Comm comm_;
  int rank_ = 0, size_ = 1;
  int bodies_ = 0;
  std::vector<deck::ContactPair> pairs_;
  std::vector<int> pair_index_;  // [bodies x bodies] -> pairs_ index, -1: not in contact
  double dt_c_ = 0.0;
  double dt_ = 0.0;  // the step that ended at t^n (the slaves' sliding for the friction)
  std::vector<std::array<double, 3>> pair_force_;
  std::vector<PairPenetration> pair_penetration_;
};

}  // namespace hvi::driver
