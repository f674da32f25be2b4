#include "hvi/analysis/slab_decomposition.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hvi/parallel/row_exchange.hpp"

namespace hvi::analysis {

namespace {

constexpr int kBins = 4096;  // per histogram level: cuts resolve 1/4096^2 of the extent

struct Slabs {
  int axis = 0;
  std::vector<double> lower;  // lower bound of slab r + 1; slab 0 starts at -infinity
  int owner(double v) const { return static_cast<int>(std::upper_bound(lower.begin(), lower.end(), v) - lower.begin()); }
};

// Slab boundaries at the quantiles r/size of the coordinate along the longest axis.
Slabs balance_slabs(std::span<const double> x, std::size_t n, int size, MPI_Comm comm) {
  double box[6];  // minima, then negated maxima: one MIN reduction
  std::fill(box, box + 6, std::numeric_limits<double>::infinity());
  for (std::size_t i = 0; i < n; ++i)
    for (int k = 0; k < 3; ++k) {
      box[k] = std::min(box[k], x[3 * i + k]);
      box[3 + k] = std::min(box[3 + k], -x[3 * i + k]);
    }
  MPI_Allreduce(MPI_IN_PLACE, box, 6, MPI_DOUBLE, MPI_MIN, comm);
  long long total = static_cast<long long>(n);
  MPI_Allreduce(MPI_IN_PLACE, &total, 1, MPI_LONG_LONG, MPI_SUM, comm);

  Slabs slabs;
  double extent = 0.0;
  for (int k = 0; k < 3; ++k)
    if (total > 0 && -box[3 + k] - box[k] > extent) {
      extent = -box[3 + k] - box[k];
      slabs.axis = k;
    }
  slabs.lower.assign(size - 1, std::numeric_limits<double>::infinity());
  if (!(extent > 0.0)) return slabs;  // no points, or all in one plane across the axes: rank 0 owns them
  const double lo = box[slabs.axis], scale = kBins / extent;
  auto position_in_bins = [&](std::size_t i) { return std::clamp((x[3 * i + slabs.axis] - lo) * scale, 0.0, kBins - 0.5); };

  // Level 1: which bin holds each cut.
  std::vector<long long> count(kBins, 0);
  for (std::size_t i = 0; i < n; ++i) ++count[static_cast<int>(position_in_bins(i))];
  MPI_Allreduce(MPI_IN_PLACE, count.data(), kBins, MPI_LONG_LONG, MPI_SUM, comm);
  std::vector<int> cut_bin(size - 1);
  std::vector<long long> before(size - 1), target(size - 1);
  std::vector<int> slot_of_bin(kBins, -1);
  int slots = 0;
  {
    long long below = 0;
    int b = 0;
    for (int r = 1; r < size; ++r) {
      target[r - 1] = total * r / size;
      while (below + count[b] <= target[r - 1] && b + 1 < kBins) below += count[b++];
      cut_bin[r - 1] = b;
      before[r - 1] = below;
      if (slot_of_bin[b] < 0) slot_of_bin[b] = slots++;
    }
  }
  // Level 2: the bins holding cuts, each split again.
  std::vector<long long> fine(static_cast<std::size_t>(slots) * kBins, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double u = position_in_bins(i);
    const int slot = slot_of_bin[static_cast<int>(u)];
    if (slot >= 0) ++fine[static_cast<std::size_t>(slot) * kBins + std::min(kBins - 1, static_cast<int>((u - std::floor(u)) * kBins))];
  }
  MPI_Allreduce(MPI_IN_PLACE, fine.data(), static_cast<int>(fine.size()), MPI_LONG_LONG, MPI_SUM, comm);
  for (int r = 1; r < size; ++r) {
    const long long* sub = &fine[static_cast<std::size_t>(slot_of_bin[cut_bin[r - 1]]) * kBins];
    long long below = before[r - 1];
    int s = 0;
    while (below + sub[s] <= target[r - 1] && s + 1 < kBins) below += sub[s++];
    slabs.lower[r - 1] = lo + (cut_bin[r - 1] + static_cast<double>(s) / kBins) / scale;
  }
  return slabs;
}

}  // namespace

void distribute_in_slabs(FieldTable& table, std::size_t& n_owned, int position_column, double radius,
                         parallel::HaloPlan& halo, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  table.resize(n_owned);
  if (size == 1) {
    halo.build(table, n_owned, {}, comm);
    return;
  }
  const Slabs slabs = balance_slabs(table.get<double>(position_column), n_owned, size, comm);
  {
    const auto x = table.get<double>(position_column);
    std::vector<std::int32_t> destination(n_owned);
    for (std::size_t i = 0; i < n_owned; ++i) destination[i] = slabs.owner(x[3 * i + slabs.axis]);
    parallel::migrate_rows(table, n_owned, destination, comm);
    n_owned = table.rows();
  }

  // Ghosts: a point goes to every other slab within `radius` along the axis (a margin covers the
  // rounding of v +- radius), grouped by destination with rows ascending.
  const auto x = table.get<double>(position_column);
  std::vector<std::vector<std::int32_t>> rows_for(size);
  for (std::size_t i = 0; i < n_owned; ++i) {
    const double v = x[3 * i + slabs.axis];
    const double reach = radius * (1.0 + 1e-9) + 1e-15 * std::abs(v);
    const int first = slabs.owner(v - reach), last = slabs.owner(v + reach);
    for (int r = first; r <= last; ++r)
      if (r != rank) rows_for[r].push_back(static_cast<std::int32_t>(i));
  }
  std::vector<parallel::SendEntry> sends;
  for (int r = 0; r < size; ++r)
    for (const std::int32_t row : rows_for[r]) sends.push_back({row, r});
  halo.build(table, n_owned, sends, comm);
}

}  // namespace hvi::analysis
