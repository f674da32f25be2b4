#pragma once
// The progress line on rank 0 (issue: step, simulated time and per cent, dt, wall time, ETA,
// relative energy error), one whole line at a time so it reads the same in a terminal and in a log:
//   step   1200  t 2.400e-05 s  30.0%  dt 2.10e-08 s  wall 00:01:12  ETA 00:02:50  dE/E +1.2e-04
// The ETA is the steps left at the current dt times the wall time per step since the last line: when
// the step falls (the flattening foot of an FE Taylor bar: 1e-8 to 2e-9 s) it grows at once, where
// an estimate from the share of simulated time done would stay far too short until the end.
#include <chrono>

#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

class Progress {
 public:
  Progress(const deck::Model& model, const Clock& start);
  // Prints when progress_interval wall seconds have passed since the last line, and always when last.
  void report(const Clock& clock, const Totals& totals, bool last);
  double elapsed() const;  // wall seconds since construction

 private:
  double fraction(const Clock& clock) const;  // of the run from its (re)start, by time or by steps
  double remaining_steps(const Clock& clock) const;  // at the current dt, or to max_steps
  const deck::Model& model_;
  Clock start_;
  std::chrono::steady_clock::time_point wall_start_, last_print_;
  long long last_step_ = 0;
  bool printed_ = false;
};

}  // namespace hvi::driver
