#pragma once
// Fragment detection on the particles of a running simulation (docs/deck.md [fragments], thesis 4.5):
// the clustering of analysis/fragments.hpp on the simulation's own partition and ghosts, so it
// costs a pass over the particles and a few halo exchanges, no redistribution.
#include <string>
#include <vector>

#include "hvi/analysis/fragments.hpp"
#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

struct DetectedFragments {
  analysis::FragmentResult result;  // fragment: per owned particle, -1 for the bodies not clustered
  double eps = 0.0;                 // the link distance used
};

// Clusters the particles of `bodies` (body indices) at t^n (after kick()), velocities v^n. The
// link distance is settings.eps, or 1.2 x the median smoothing length of those particles.
// Collective.
DetectedFragments detect_fragments(const Simulation& sim, const deck::FragmentSettings& settings,
                                   const std::vector<int>& bodies);

// "fragments_NNNNNN.csv" for field output `index` (docs/output.md).
std::string fragment_table_name(int index);

}  // namespace hvi::driver
