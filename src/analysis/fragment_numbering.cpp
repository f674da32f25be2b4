#include "fragment_numbering.hpp"

#include <algorithm>
#include <cmath>
#include <numeric>
#include <vector>

namespace hvi::analysis::detail {

namespace {

// Sums are integers, so they do not depend on the order in which ranks and rows add up. Each
// particle contributes a 62-bit fixed-point value, scaled by a power of two from the global
// largest magnitude of the quantity; a 128-bit sum (a GCC/Clang built-in) holds 2^65 of them.
using Fixed = __int128;

class FixedPoint {
 public:
  explicit FixedPoint(double max_abs) {
    int exponent = 0;
    if (max_abs > 0.0) std::frexp(max_abs, &exponent);  // max_abs < 2^exponent
    shift_ = std::clamp(62 - exponent, -1000, 1000);
    factor_ = std::ldexp(1.0, shift_);
  }
  std::int64_t encode(double value) const { return std::llrint(value * factor_); }
  double decode(Fixed sum) const { return std::ldexp(static_cast<double>(sum), -shift_); }

 private:
  int shift_ = 0;
  double factor_ = 1.0;
};

enum Sum { kSumMass, kSumMomentX, kSumMomentY, kSumMomentZ, kSumMomentumX, kSumMomentumY, kSumMomentumZ, kSumCount };

struct ClusterSums {
  std::uint64_t label = 0;
  std::int64_t particles = 0;
  Fixed sum[kSumCount] = {};
  void add(const ClusterSums& other) {
    particles += other.particles;
    for (int k = 0; k < kSumCount; ++k) sum[k] += other.sum[k];
  }
};

// The MPI type of one T, sent as bytes (every rank runs the same binary).
class RecordType {
 public:
  explicit RecordType(std::size_t bytes) {
    MPI_Type_contiguous(static_cast<int>(bytes), MPI_BYTE, &type_);
    MPI_Type_commit(&type_);
  }
  RecordType(const RecordType&) = delete;
  RecordType& operator=(const RecordType&) = delete;
  ~RecordType() { MPI_Type_free(&type_); }
  MPI_Datatype get() const { return type_; }

 private:
  MPI_Datatype type_;
};

std::vector<int> offsets_of(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size() + 1, 0);
  std::inclusive_scan(counts.begin(), counts.end(), offsets.begin() + 1);
  return offsets;
}

// send holds the records for rank 0, then for rank 1, ... (send_counts of each).
template <class T>
std::vector<T> exchange(const std::vector<T>& send, const std::vector<int>& send_counts, std::vector<int>& recv_counts,
                        MPI_Comm comm) {
  recv_counts.assign(send_counts.size(), 0);
  MPI_Alltoall(send_counts.data(), 1, MPI_INT, recv_counts.data(), 1, MPI_INT, comm);
  const std::vector<int> send_at = offsets_of(send_counts), recv_at = offsets_of(recv_counts);
  std::vector<T> recv(static_cast<std::size_t>(recv_at.back()));
  const RecordType type(sizeof(T));
  MPI_Alltoallv(send.data(), send_counts.data(), send_at.data(), type.get(), recv.data(), recv_counts.data(),
                recv_at.data(), type.get(), comm);
  return recv;
}

template <class T>
std::vector<T> gather_on_root(const std::vector<T>& local, std::vector<int>& counts, MPI_Comm comm) {
  int size = 1, rank = 0;
  MPI_Comm_size(comm, &size);
  MPI_Comm_rank(comm, &rank);
  const int n = static_cast<int>(local.size());
  counts.assign(size, 0);
  MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
  const std::vector<int> at = offsets_of(counts);
  std::vector<T> all(rank == 0 ? static_cast<std::size_t>(at.back()) : 0);
  const RecordType type(sizeof(T));
  MPI_Gatherv(local.data(), n, type.get(), all.data(), counts.data(), at.data(), type.get(), 0, comm);
  return all;
}

// max over rows r < n and components k of |m[r] * v[3 r + k]|, one running maximum per component
// (independent chains, so the loop runs at memory speed).
double largest_product(std::span<const double> m, std::span<const double> v, std::size_t n) {
  double largest[3] = {0.0, 0.0, 0.0};
  for (std::size_t r = 0; r < n; ++r)
    for (int k = 0; k < 3; ++k) largest[k] = std::max(largest[k], std::abs(m[r] * v[3 * r + k]));
  return std::max({largest[0], largest[1], largest[2]});
}

FragmentRow table_row(std::int64_t id, const ClusterSums& s, const FixedPoint& mass, const FixedPoint& moment,
                      const FixedPoint& momentum) {
  FragmentRow row;
  row.fragment = id;
  row.particles = s.particles;
  row.mass = mass.decode(s.sum[kSumMass]);
  row.x = moment.decode(s.sum[kSumMomentX]) / row.mass;
  row.y = moment.decode(s.sum[kSumMomentY]) / row.mass;
  row.z = moment.decode(s.sum[kSumMomentZ]) / row.mass;
  row.vx = momentum.decode(s.sum[kSumMomentumX]) / row.mass;
  row.vy = momentum.decode(s.sum[kSumMomentumY]) / row.mass;
  row.vz = momentum.decode(s.sum[kSumMomentumZ]) / row.mass;
  const double v2 = row.vx * row.vx + row.vy * row.vy + row.vz * row.vz;
  row.speed = std::sqrt(v2);
  row.kinetic_energy = 0.5 * row.mass * v2;
  return row;
}

}  // namespace

FragmentResult number_fragments(const PointSet& points, std::span<const std::int32_t> component,
                                std::span<const std::uint64_t> label, int dust, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::size_t n = points.n_owned;
  const bool moving = !points.velocity.empty();

  // Fixed-point scales from the global largest magnitudes: mass, mass * position, mass * velocity.
  double max_abs[3] = {0.0, 0.0, 0.0};
  // (Excluded rows widen the scales a little; they are not summed.)
  for (std::size_t r = 0; r < n; ++r) max_abs[0] = std::max(max_abs[0], std::abs(points.mass[r]));
  max_abs[1] = largest_product(points.mass, points.position, n);
  if (moving) max_abs[2] = largest_product(points.mass, points.velocity, n);
  MPI_Allreduce(MPI_IN_PLACE, max_abs, 3, MPI_DOUBLE, MPI_MAX, comm);
  const FixedPoint mass_scale(max_abs[0]), moment_scale(max_abs[1]), momentum_scale(max_abs[2]);

  // This rank's part of each cluster: one record per local component with owned rows.
  std::vector<std::int32_t> record_of(label.size(), -1);
  std::vector<ClusterSums> records;
  ClusterSums noise;
  for (std::size_t r = 0; r < n; ++r) {
    const std::int32_t c = component[r];
    if (c == kExcluded) continue;
    ClusterSums* sums = &noise;
    if (c >= 0) {
      if (record_of[c] < 0) {
        record_of[c] = static_cast<std::int32_t>(records.size());
        records.push_back({label[c]});
      }
      sums = &records[record_of[c]];
    }
    const double m = points.mass[r];
    ++sums->particles;
    sums->sum[kSumMass] += mass_scale.encode(m);
    for (int k = 0; k < 3; ++k) {
      sums->sum[kSumMomentX + k] += moment_scale.encode(m * points.position[3 * r + k]);
      if (moving) sums->sum[kSumMomentumX + k] += momentum_scale.encode(m * points.velocity[3 * r + k]);
    }
  }

  // To the label's owner, grouped by destination.
  std::vector<int> send_counts(size, 0), recv_counts;
  for (const ClusterSums& s : records) ++send_counts[s.label % size];
  std::vector<int> next = offsets_of(send_counts);
  std::vector<std::int32_t> sent_at(records.size());
  std::vector<ClusterSums> send(records.size());
  for (std::size_t i = 0; i < records.size(); ++i) {
    sent_at[i] = next[records[i].label % size]++;
    send[sent_at[i]] = records[i];
  }
  const std::vector<ClusterSums> received = exchange(send, send_counts, recv_counts, comm);

  // The owner adds up the parts of each label.
  std::vector<std::int32_t> by_label(received.size());
  std::iota(by_label.begin(), by_label.end(), 0);
  std::sort(by_label.begin(), by_label.end(),
            [&](std::int32_t a, std::int32_t b) { return received[a].label < received[b].label; });
  std::vector<ClusterSums> clusters;
  std::vector<std::int32_t> cluster_of(received.size());
  for (const std::int32_t i : by_label) {
    if (clusters.empty() || clusters.back().label != received[i].label) clusters.push_back({received[i].label});
    clusters.back().add(received[i]);
    cluster_of[i] = static_cast<std::int32_t>(clusters.size()) - 1;
  }
  std::vector<ClusterSums> fragments;
  std::vector<std::int32_t> fragment_cluster;
  ClusterSums dust_here = noise;
  for (std::size_t c = 0; c < clusters.size(); ++c) {
    if (clusters[c].particles >= dust) {
      fragments.push_back(clusters[c]);
      fragment_cluster.push_back(static_cast<std::int32_t>(c));
    } else {
      dust_here.add(clusters[c]);
    }
  }

  // Rank 0 numbers all fragments and builds the table.
  std::vector<int> fragment_counts;
  const std::vector<ClusterSums> all = gather_on_root(fragments, fragment_counts, comm);
  std::vector<int> dust_counts;
  const std::vector<ClusterSums> all_dust = gather_on_root(std::vector<ClusterSums>{dust_here}, dust_counts, comm);
  FragmentResult result;
  std::vector<std::int64_t> all_ids(all.size());
  if (rank == 0) {
    std::vector<std::int32_t> order(all.size());
    std::iota(order.begin(), order.end(), 0);
    std::sort(order.begin(), order.end(), [&](std::int32_t a, std::int32_t b) {
      if (all[a].sum[kSumMass] != all[b].sum[kSumMass]) return all[a].sum[kSumMass] > all[b].sum[kSumMass];
      return all[a].label < all[b].label;
    });
    ClusterSums total, dust_total;
    for (std::size_t k = 0; k < order.size(); ++k) {
      all_ids[order[k]] = static_cast<std::int64_t>(k) + 1;
      result.table.push_back(table_row(static_cast<std::int64_t>(k) + 1, all[order[k]], mass_scale, moment_scale,
                                       momentum_scale));
      total.add(all[order[k]]);
    }
    for (const ClusterSums& d : all_dust) dust_total.add(d);
    total.add(dust_total);
    result.fragments = static_cast<std::int64_t>(all.size());
    result.particles = total.particles;
    result.dust_particles = dust_total.particles;
    result.total_mass = mass_scale.decode(total.sum[kSumMass]);
    result.dust_mass = mass_scale.decode(dust_total.sum[kSumMass]);
  }
  std::int64_t counts[3] = {result.fragments, result.particles, result.dust_particles};
  double masses[2] = {result.total_mass, result.dust_mass};
  MPI_Bcast(counts, 3, MPI_INT64_T, 0, comm);
  MPI_Bcast(masses, 2, MPI_DOUBLE, 0, comm);
  result.fragments = counts[0];
  result.particles = counts[1];
  result.dust_particles = counts[2];
  result.total_mass = masses[0];
  result.dust_mass = masses[1];

  // Ids back: rank 0 to the owners, owners to every rank that sent a part.
  std::vector<std::int64_t> my_ids(fragments.size());
  const std::vector<int> gathered_at = offsets_of(fragment_counts);
  MPI_Scatterv(all_ids.data(), fragment_counts.data(), gathered_at.data(), MPI_INT64_T, my_ids.data(),
               static_cast<int>(my_ids.size()), MPI_INT64_T, 0, comm);
  std::vector<std::int64_t> cluster_id(clusters.size(), 0);
  for (std::size_t f = 0; f < fragments.size(); ++f) cluster_id[fragment_cluster[f]] = my_ids[f];
  std::vector<std::int64_t> reply(received.size());
  for (std::size_t i = 0; i < received.size(); ++i) reply[i] = cluster_id[cluster_of[i]];
  std::vector<int> back_counts;
  const std::vector<std::int64_t> ids = exchange(reply, recv_counts, back_counts, comm);

  result.fragment.resize(n);
  for (std::size_t r = 0; r < n; ++r) {
    const std::int32_t c = component[r];
    result.fragment[r] = c == kExcluded ? -1 : c < 0 ? 0 : ids[sent_at[record_of[c]]];
  }
  return result;
}

}  // namespace hvi::analysis::detail
