#pragma once
// The inputs of `hvi fragments` (docs/design.md "Command line"): an hvi field output (.h5, docs/output.md
// /particles/*) or a CSV point cloud with the header x,y,z,mass[,vx,vy,vz]. Every rank reads its
// own block of rows (HDF5) or of bytes (CSV), so reading scales with the ranks like the rest.
// Errors are agreed on by all ranks and thrown everywhere as hvi::InputError naming the file (and,
// for CSV, the line).
#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hvi/analysis/global_median.hpp"
#include "hvi/core/field_table.hpp"

namespace hvi::analysis::detail {

struct PointCloud {
  FieldTable table;       // this rank's rows, all columns persistent
  std::size_t n_owned = 0;
  int id = -1, position = -1, mass = -1;
  int velocity = -1;      // -1: the input has no velocities
  int failed = -1;        // -1: the input has no failed flags
  int excluded = -1;      // -1: every row is clustered; else 1 for the rows of bodies left out
  std::int64_t total = 0; // points over all ranks
  std::optional<double> median_smoothing_length;  // .h5 with /particles/smoothing_length only
};

// /particles/position, mass, and when present id (else the row index), velocity, failed,
// smoothing_length. With `bodies` (indices as in /particles/body), the rows of other bodies are
// marked excluded and the median smoothing length is that of the chosen bodies. Collective.
PointCloud read_hvi_output(const std::string& path, MPI_Comm comm, const std::vector<int>* bodies = nullptr);

// Global ids are the data rows' order in the file (0, 1, ...). Blank lines are skipped. Collective.
PointCloud read_csv_points(const std::string& path, MPI_Comm comm);

}  // namespace hvi::analysis::detail
