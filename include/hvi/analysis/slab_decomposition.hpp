#pragma once
// Owners and ghosts for a one-off analysis of a point cloud read from a file (hvi fragments), where
// the simulation's decomposition (parallel::Decomposition, METIS on work cells) is not at hand and
// would cost more than the clustering itself (measured at 10^7 points: 13 s against under 2 s for
// reading and clustering). The cloud is cut into slabs of equal point counts along its longest
// axis (a two-level histogram of that coordinate, so one outlier far away does not spoil the
// balance); every point moves to the owner of its slab, and points within `radius` of another
// slab are sent there as ghosts. Cost: two passes over the points and one migration. The ghost
// layers are 2 radius thick per cut, so this suits runs whose slabs are many radii thick, which
// is what an analysis on a few ranks has.
#include <mpi.h>

#include <cstddef>

#include "hvi/core/field_table.hpp"
#include "hvi/parallel/halo_plan.hpp"

namespace hvi::analysis {

// Rows [0, n_owned) of `table` are this rank's share of the cloud (any share, e.g. a block of rows
// of a file). Afterwards they are the points of this rank's slab and the ghosts follow them, in the
// layout of `halo` (all persistent columns travel). Collective.
void distribute_in_slabs(FieldTable& table, std::size_t& n_owned, int position_column, double radius,
                         parallel::HaloPlan& halo, MPI_Comm comm);

}  // namespace hvi::analysis
