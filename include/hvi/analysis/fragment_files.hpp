#pragma once
// The fragment files (docs/output.md "fragments_*.csv"): the table, one row per fragment, largest mass
// first; and the cumulative mass distribution N(>=m), the number of fragments of mass m or more
// (thesis 6.1.3, Fig. 6.8), one row per distinct fragment mass, largest first. Dust is in neither:
// it is not a fragment (its share is in the summary of hvi fragments). Written by one process
// (rank 0); numbers with 11 significant digits, like history.csv.
#include <span>
#include <string>

#include "hvi/analysis/fragments.hpp"

namespace hvi::analysis {

// Header: fragment,particles,mass,x,y,z,vx,vy,vz,speed,kinetic_energy. Throws std::runtime_error
// when the file cannot be written.
void write_fragment_table(const std::string& path, std::span<const FragmentRow> rows);

// Header: mass,count_greater_or_equal. `rows` largest first, as find_fragments returns them.
void write_mass_distribution(const std::string& path, std::span<const FragmentRow> rows);

// "<dir>/<stem>_distribution.csv" for the table "<dir>/<stem>.csv".
std::string distribution_path(const std::string& table_path);

}  // namespace hvi::analysis
