#pragma once
// Verlet neighbour lists from a cell list, with a skin (thesis 3.3; docs/design.md). The list is a half
// list: every interacting pair with an owned member appears once, under the member with the lower key
// (the particle's global id in a run), which may be a ghost row. A pair (a, b) is listed when
//   |x_a - x_b| < support * (h_a + h_b)/2 + skin
// at build time, so the list stays complete until particles have moved by skin/2 in total or the
// smoothing lengths have grown by the rest of the skin (needs_rebuild).
//
// Why the key and not the row decides: a pair loop walks the rows in ascending key (`visit`) and each
// row's pairs in ascending key of the neighbour. It adds each pair to both of its members, so an owned
// particle receives first the pairs of its lower-keyed neighbours, one by one in key order (as their
// rows are walked), then the sum over its higher-keyed neighbours in key order. Which neighbours are
// owned here and which are ghosts does not enter: a sum has the same bits on any partition
// (docs/reliability.md "Repeatable results"). Sums onto ghost rows are scratch.
#include <cstdint>
#include <span>
#include <vector>

namespace hvi::sph {

struct NeighbourList {
  std::vector<std::int32_t> offsets;     // [rows + 1], rows = all rows, owned and ghost
  std::vector<std::int32_t> neighbours;  // rows b of the pairs listed under row a: offsets[a]..offsets[a+1]
  std::vector<std::int32_t> visit;       // every row, in ascending key: the order pair loops walk the rows
  double support = 2.0;                  // kernel support in units of h
  double skin = 0.0;                     // absolute, m
  std::size_t rows() const { return offsets.empty() ? 0 : offsets.size() - 1; }
  std::size_t pair_count() const { return neighbours.size(); }
};

// Builds the list over rows [0, n_total) of positions x ([3 n_total]), smoothing lengths h and keys
// ([n_total], distinct; empty: the row index, so that owned-ghost pairs are listed under the owned row).
void build_neighbour_list(std::span<const double> x, std::span<const double> h, std::span<const std::uint64_t> key,
                          std::size_t n_owned, double support, double skin, NeighbourList& list);

// Removes the pairs whose rows carry different `group` values (e.g. bodies), keeping the order.
void keep_pairs_within_groups(std::span<const std::int32_t> group, NeighbourList& list);

// Where route_pairs sends a pair, by the groups (bodies) of its two rows.
enum class PairRoute : std::uint8_t { Keep, Move, Drop };

// Splits the list by route[group_a * groups + group_b]: Keep stays, Move goes to `moved` (rebuilt
// with the same rows, visiting order, support and skin), Drop goes; the order is kept in both.
void route_pairs(std::span<const std::int32_t> group, std::span<const PairRoute> route, int groups,
                 NeighbourList& list, NeighbourList& moved);

// Has any pair possibly come into range since the build? max_displacement is the largest distance a
// particle moved since the build, max_h_growth the largest increase of h (both over all ranks).
inline bool needs_rebuild(const NeighbourList& list, double max_displacement, double max_h_growth) {
  return 2.0 * max_displacement + list.support * max_h_growth >= list.skin;
}

}  // namespace hvi::sph
