#pragma once
// Ownership and ghosts for a table of items with positions (docs/design.md "Parallel design").
// rebuild() is called whenever the neighbour lists are rebuilt (items moved by half the skin):
//   1. ghost rows are dropped;
//   2. when forced, when the work cells are smaller than the interaction radius, or when the work
//      the ranks would own is out of balance by more than the threshold, the work cells are
//      repartitioned (METIS);
//   3. every owned row moves to the owner of the cell it is in now (PetscSF migration);
//   4. owned rows are sorted along a Z-order curve (cache locality for the pair loops);
//   5. rows within the interaction radius of another rank's cells are sent there as ghosts.
#include <mpi.h>

#include <cstddef>

#include "hvi/core/field_table.hpp"
#include "hvi/parallel/halo_plan.hpp"
#include "hvi/parallel/work_cells.hpp"

namespace hvi::parallel {

struct RebuildReport {
  bool repartitioned = false;
  double imbalance = 1.0;   // max over mean of the rows ranks would own without repartitioning
};

class Decomposition {
 public:
  Decomposition(MPI_Comm comm, double rebalance_threshold);

  RebuildReport rebuild(FieldTable& table, std::size_t& n_owned, int position_column, double radius,
                        bool force_repartition);

  const HaloPlan& halo() const { return halo_; }
  const WorkCells& cells() const { return cells_; }
  MPI_Comm comm() const { return comm_; }

 private:
  MPI_Comm comm_;
  int rank_ = 0;
  int size_ = 1;
  double threshold_;
  WorkCells cells_;
  HaloPlan halo_;
};

}  // namespace hvi::parallel
