#pragma once
#include <mpi.h>

#include <optional>
#include <span>

namespace hvi::analysis {

// The lower median of the positive finite values over all ranks (exact: a radix selection on the
// bit patterns, which order positive doubles like their values); empty when there are none.
// Collective.
std::optional<double> global_median_of_positive(std::span<const double> values, MPI_Comm comm);

}  // namespace hvi::analysis
