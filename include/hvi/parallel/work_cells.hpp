#pragma once
// The partition of space into work cells (docs/design.md "Parallel design"): a uniform, unbounded grid of
// cubes no smaller than the largest interaction radius, each owned by one rank. Items take the rank
// of the cell they are in, so a pair of interacting items always sits in the same or in adjacent
// cells, and ghosts only ever come from the 26 cells around a rank's own.
//
// The owner map is replicated on every rank. It is made by METIS from a graph of the occupied cells
// (vertex weight: the items' work, edge weight: the interactions across the shared face, edge or
// corner), gathered on rank 0 and broadcast. Cells that become occupied later are given to the
// lowest rank that has items in them, until the next repartition.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <unordered_map>
#include <vector>

namespace hvi::parallel {

class WorkCells {
 public:
  double cell_size() const { return cell_size_; }
  bool empty() const { return owner_.empty(); }

  std::uint64_t key_of(const double* x) const;
  int owner_of_key(std::uint64_t key) const;  // -1 when nobody owns it yet

  // Makes a fresh partition with cells of size `cell_size` from the items' positions ([3 n]) and
  // work weights. Collective.
  void repartition(double cell_size, std::span<const double> positions, std::span<const double> weights,
                   MPI_Comm comm);
  // Gives every cell holding one of `positions` an owner. Collective.
  void adopt_new_cells(std::span<const double> positions, MPI_Comm comm);

  // Ranks other than `me` owning a cell within `radius` of x (x's cell neighbourhood only, so
  // radius <= cell_size). Appends to `ranks` without duplicates.
  void ranks_near(const double* x, double radius, int me, std::vector<int>& ranks) const;

 private:
  double cell_size_ = 0.0;
  double inv_cell_ = 0.0;
  std::unordered_map<std::uint64_t, int> owner_;
};

}  // namespace hvi::parallel
