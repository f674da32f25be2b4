#pragma once
// The rank-local steps of both clusterings, on a CellIndex of owned and ghost points (sorted
// indices, see cell_index.hpp). Nothing here communicates: fragments.cpp alternates these steps
// with the halo exchanges that make them global.
#include <cstdint>
#include <span>
#include <vector>

#include "cell_index.hpp"

namespace hvi::analysis::detail {

struct Components {
  std::vector<std::int32_t> of_point;  // per sorted point: 0..count-1, -1 for inactive points
  std::size_t count = 0;
};

// Connectivity (thesis 4.5.2): the connected components of the active points (`active` per sorted
// point; empty: all are), two points being linked when they are closer than eps.
Components connected_components(const CellIndex& index, std::span<const std::uint8_t> active);

// DBSCAN densities (thesis 4.5.3): per sorted point, the number of points within eps, itself
// included, counted until it reaches `saturation` (min-points: beyond it the point is core anyway).
// Ghost points (table row >= n_owned) are counted by their owner; here they report `saturation`.
std::vector<std::int32_t> count_neighbours(const CellIndex& index, std::size_t n_owned, std::int32_t saturation);

// DBSCAN border points: for every owned point outside the core components (component -1) that is
// within eps of a core point, the component, among those of its core neighbours, with the smallest
// label; -1 for every other point. `component` is per sorted point, `label` per component.
std::vector<std::int32_t> border_components(const CellIndex& index, std::size_t n_owned,
                                            std::span<const std::int32_t> component,
                                            std::span<const std::uint64_t> label);

}  // namespace hvi::analysis::detail
