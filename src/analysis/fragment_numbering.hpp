#pragma once
// From global cluster labels to numbered fragments: per-cluster sums go to the rank owning the
// label (label % ranks), which adds up the parts from every rank and decides dust; rank 0 gathers
// the fragments, numbers them by decreasing mass (equal masses: increasing label) and builds the
// table; each fragment id goes back the way its parts came.
#include <mpi.h>

#include <cstdint>
#include <span>

#include "hvi/analysis/fragments.hpp"

namespace hvi::analysis::detail {

// Component of a row left out altogether (PointSet::excluded): fragment -1, in no total.
constexpr std::int32_t kExcluded = -2;

// component: per owned row, -1 for noise, kExcluded; label: per component, global. Fills every field of the
// result except merge_rounds. Collective.
FragmentResult number_fragments(const PointSet& points, std::span<const std::int32_t> component,
                                std::span<const std::uint64_t> label, int dust, MPI_Comm comm);

}  // namespace hvi::analysis::detail
