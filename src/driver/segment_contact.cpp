#include "hvi/driver/segment_contact.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "hvi/parallel/item_exchange.hpp"

namespace hvi::driver {

namespace {

// A segment's reach: a slave can only be in contact with it within its depth (plus the largest
// slave radius) of its bounding box, and a little beyond its edges (the projection tolerance).
constexpr double kEdgeReach = 0.05;

struct Box {
  double lo[3], hi[3];
  bool overlaps(const Box& other) const {
    for (int c = 0; c < 3; ++c)
      if (hi[c] < other.lo[c] || other.hi[c] < lo[c]) return false;
    return true;
  }
};

Box segment_reach(const contact::Segment& s, double slave_radius) {
  Box box;
  for (int c = 0; c < 3; ++c) {
    box.lo[c] = std::min({s.x[c], s.x[3 + c], s.x[6 + c], s.x[9 + c]});
    box.hi[c] = std::max({s.x[c], s.x[3 + c], s.x[6 + c], s.x[9 + c]});
  }
  double extent = 0.0;
  for (int c = 0; c < 3; ++c) extent = std::max(extent, box.hi[c] - box.lo[c]);
  const double margin = s.depth + slave_radius + kEdgeReach * extent;
  for (int c = 0; c < 3; ++c) {
    box.lo[c] -= margin;
    box.hi[c] += margin;
  }
  return box;
}

}  // namespace

SegmentContact::SegmentContact(const deck::Model& model, MPI_Comm comm)
    : comm_(comm), bodies_(static_cast<int>(model.bodies.size())) {
  MPI_Comm_rank(comm_, &rank_);
  MPI_Comm_size(comm_, &size_);
  pair_index_.assign(static_cast<std::size_t>(bodies_) * bodies_, -1);
  for (const deck::ContactPair& pair : model.contacts) {
    if (!pair.segment_penalty()) continue;
    const int p = static_cast<int>(pairs_.size());
    pairs_.push_back(pair);
    pair_index_[pair.first * bodies_ + pair.second] = p;
    pair_index_[pair.second * bodies_ + pair.first] = p;
  }
  pair_force_.assign(pairs_.size(), {0, 0, 0});
}

void SegmentContact::follow_time_step(double dt) {
  dt_ = dt;
  if (dt_c_ == 0.0 || dt > 1.05 * dt_c_) dt_c_ = dt;
}

void SegmentContact::compute(std::span<const contact::Slave> slaves, std::span<const contact::Segment> segments,
                             std::vector<double>& slave_force, std::vector<SegmentReaction>& reactions,
                             std::vector<double>& slave_depth, std::vector<double>& slave_stick) {
  slave_force.assign(3 * slaves.size(), 0.0);
  slave_depth.assign(slaves.size(), 0.0);
  slave_stick.assign(3 * slaves.size(), 0.0);
  reactions.clear();
  for (auto& f : pair_force_) f = {0, 0, 0};
  pair_penetration_.assign(pairs_.size(), {});

  // Every rank's slave box (empty: lo > hi) and largest slave radius.
  constexpr double kHuge = std::numeric_limits<double>::max();
  double mine[7] = {kHuge, kHuge, kHuge, -kHuge, -kHuge, -kHuge, 0.0};
  for (const contact::Slave& s : slaves)
    for (int c = 0; c < 3; ++c) {
      mine[c] = std::min(mine[c], s.x[c] - s.radius);
      mine[3 + c] = std::max(mine[3 + c], s.x[c] + s.radius);
      mine[6] = std::max(mine[6], s.radius);
    }
  std::vector<double> all(7 * static_cast<std::size_t>(size_));
  MPI_Allgather(mine, 7, MPI_DOUBLE, all.data(), 7, MPI_DOUBLE, comm_);
  double radius = 0.0;
  std::vector<Box> slave_box(size_);
  for (int r = 0; r < size_; ++r) {
    radius = std::max(radius, all[7 * r + 6]);
    slave_box[r] = {{all[7 * r], all[7 * r + 1], all[7 * r + 2]}, {all[7 * r + 3], all[7 * r + 4], all[7 * r + 5]}};
  }

  // Our segments to every other rank within their reach (each with its index here).
  std::vector<std::vector<contact::Segment>> outgoing(size_);
  std::vector<std::vector<std::int64_t>> outgoing_index(size_);
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const Box reach = segment_reach(segments[k], radius);
    for (int r = 0; r < size_; ++r) {
      if (r == rank_ || !reach.overlaps(slave_box[r])) continue;
      outgoing[r].push_back(segments[k]);
      outgoing_index[r].push_back(static_cast<std::int64_t>(k));
    }
  }
  std::vector<int> source;
  const std::vector<contact::Segment> received = parallel::exchange_items(outgoing, comm_, &source);
  const std::vector<std::int64_t> received_index = parallel::exchange_items(outgoing_index, comm_);

  std::vector<contact::Segment> candidates(segments.begin(), segments.end());
  candidates.insert(candidates.end(), received.begin(), received.end());
  const auto in_pair = [this](int a, int b) { return pair_of(a, b) >= 0; };  // (a, a): a self-contact pair
  const auto settings = [this](int a, int b) {
    const deck::ContactPair& pair = pairs_[pair_of(a, b)];
    return contact::PenaltySettings{pair.penalty_scale, pair.damping, pair.friction};
  };
  const std::vector<contact::ContactHit> hits =
      contact::find_node_to_segment_contacts(slaves, candidates, in_pair, settings, dt_c_, dt_);

  std::vector<std::vector<SegmentReaction>> remote(size_);
  for (const contact::ContactHit& hit : hits) {
    const contact::Slave& slave = slaves[hit.slave];
    const contact::Segment& segment = candidates[hit.segment];
    for (int c = 0; c < 3; ++c) slave_force[3 * hit.slave + c] += hit.force[c];
    slave_depth[hit.slave] = hit.penetration;
    for (int c = 0; c < 3; ++c) slave_stick[3 * hit.slave + c] = hit.stick[c];
    const int p = pair_of(slave.body, segment.body);
    if (-hit.gap > overlap_threshold(slave, segment)) {
      pair_penetration_[p].count += 1;
      pair_penetration_[p].depth = std::max(pair_penetration_[p].depth, -hit.gap);
    }
    if (pairs_[p].first == pairs_[p].second) {
      // Self-contact: the body's forces on itself cancel, and so would the sum over its slaves (the
      // two sides of a fold push each other apart); its size is the sum of the hits' magnitudes.
      pair_force_[p][0] += std::sqrt(hit.force[0] * hit.force[0] + hit.force[1] * hit.force[1] +
                                     hit.force[2] * hit.force[2]);
    } else {
      const double sign = slave.body == pairs_[p].first ? 1.0 : -1.0;
      for (int c = 0; c < 3; ++c) pair_force_[p][c] += sign * hit.force[c];
    }
    SegmentReaction reaction{};
    reaction.slave_key = slave_key(slave);
    contact::add_segment_reactions(hit, reaction.force);
    if (hit.segment < segments.size()) {
      reaction.segment = static_cast<std::int64_t>(hit.segment);
      reactions.push_back(reaction);
    } else {
      const std::size_t r = hit.segment - segments.size();
      reaction.segment = received_index[r];
      remote[source[r]].push_back(reaction);
    }
  }
  for (const SegmentReaction& reaction : parallel::exchange_items(remote, comm_)) reactions.push_back(reaction);
}

}  // namespace hvi::driver
