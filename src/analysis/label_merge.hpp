#pragma once
// Local components made global: a fragment that spans several ranks is one fragment. Every
// component starts with a provisional label (the smallest global id among its rows, ghosts
// included); rounds of "owners' labels to their ghost copies, each component takes the smallest
// label among its rows" run until a global reduction reports that no label changed. Every link
// between rows of different ranks is seen on both ranks (both rows are within eps of each other,
// so each is a ghost of the other's owner), so the smallest id of a fragment reaches every
// component of it; a round moves it at least one rank further along the fragment.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "hvi/parallel/halo_plan.hpp"

namespace hvi::analysis::detail {

// component: per row of the halo's layout (owned rows, then ghosts), -1 for rows in no component.
// label: per component, updated in place. Returns the number of rounds (halo exchanges; 0 when
// no rank has ghosts). Collective.
int merge_labels_across_ranks(const parallel::HaloPlan& halo, std::span<const std::int32_t> component,
                              std::vector<std::uint64_t>& label, MPI_Comm comm);

}  // namespace hvi::analysis::detail
