#pragma once
// `hvi fragments INPUT [--method connectivity|dbscan] [--eps L] [--min-points K] [--dust N] [--csv FILE]
//                      [--bodies I,J,...]`
// (docs/design.md "Command line"). INPUT is an hvi field output (.h5) or a CSV point cloud (.csv) with
// the header x,y,z,mass[,vx,vy,vz]. Runs on any number of ranks and writes
//   FILE (default <INPUT dir>/<INPUT stem>_fragments.csv): the fragment table (fragment_files.hpp);
//   <FILE stem>_distribution.csv next to it: the cumulative distribution N(>=m);
//   a summary on rank 0's stdout: counts, the largest fragments, the dust fraction, timings.
// Defaults, chosen for SPH output (h = h_factor * spacing, h_factor 1.3 by default):
//   --eps: 1.2 x the median smoothing length when INPUT has /particles/smoothing_length (about
//          1.6 spacings: face and edge neighbours of a lattice linked, a crack opened by half a
//          spacing separates); required otherwise;
//   --dust 2: single particles are dust (a one-particle "fragment" is below the resolution);
//          --dust 1 or 0 keeps every cluster;
//   --min-points 4 (thesis Fig. 4.11), DBSCAN only.
// Failed particles (/particles/failed) take part in no link (FragmentsOptions::skip_failed).
// --bodies (an hvi output only) clusters the particles of those bodies (their /particles/body
// indices, the deck's [[body]] order from 0) and leaves the others out of every count, as the
// in-run detection leaves out explosives.
#include <mpi.h>

#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace hvi::analysis {

struct FragmentsOptions {
  std::string input;
  std::optional<std::string> method;  // --method: "connectivity" (default) or "dbscan"
  std::optional<double> eps;          // --eps
  std::optional<long long> min_points; // --min-points
  std::optional<long long> dust;      // --dust
  std::optional<std::string> csv;     // --csv
  std::optional<std::vector<int>> bodies;  // --bodies 0,2: only these bodies (.h5 input), by /particles/body
  bool skip_failed = true;
};

// Is `option` one of the options above (--method, --eps, --min-points, --dust, --csv, --bodies)?
bool is_fragments_option(std::string_view option);
// Stores the value of such an option; throws InputError ({"command line"}, option, ...) for a
// malformed number.
void set_fragments_option(FragmentsOptions& options, std::string_view option, const std::string& value);

// Runs the command; returns the exit code (0). Throws InputError for bad input (exit code 2):
// a missing or malformed INPUT (with file and line for CSV), a bad option value, an unwritable
// output. Collective.
int run_fragments_command(const FragmentsOptions& options, MPI_Comm comm);

}  // namespace hvi::analysis
