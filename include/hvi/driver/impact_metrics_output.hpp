#pragma once
// OUT/metrics.csv at the end of a run (docs/output.md "metrics.csv"; thesis 7.2, 8.1.5): the contact
// force of every body from history.csv, and, with [metrics] impactor/target, the release, damage
// and residual-motion metrics from the final state.
#include <string>

#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

// `history` is the run's history.csv (read on rank 0: it holds the rows of earlier, restarted
// parts of the run too). Collective; rank 0 writes `path`.
void write_impact_metrics(Simulation& sim, const std::string& history, const std::string& path);

}  // namespace hvi::driver
