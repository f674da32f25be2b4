#include "hvi/driver/progress.hpp"

#include <algorithm>
#include <cstdio>
#include <string>

#include "hvi/core/log.hpp"

namespace hvi::driver {

namespace {

std::string hms(double seconds) {
  if (!(seconds >= 0.0) || seconds > 1e8) return "--:--:--";
  const long s = static_cast<long>(seconds + 0.5);
  char text[32];
  std::snprintf(text, sizeof text, "%02ld:%02ld:%02ld", s / 3600, (s / 60) % 60, s % 60);
  return text;
}

}  // namespace

Progress::Progress(const deck::Model& model, const Clock& start)
    : model_(model),
      start_(start),
      wall_start_(std::chrono::steady_clock::now()),
      last_print_(wall_start_),
      last_step_(start.step) {}

double Progress::elapsed() const {
  return std::chrono::duration<double>(std::chrono::steady_clock::now() - wall_start_).count();
}

double Progress::fraction(const Clock& clock) const {
  const double span = model_.run.end_time - start_.time;
  double f = span > 0.0 ? (clock.time - start_.time) / span : 1.0;
  if (model_.run.max_steps && *model_.run.max_steps > start_.step)
    f = std::max(f, static_cast<double>(clock.step - start_.step) / static_cast<double>(*model_.run.max_steps - start_.step));
  return std::clamp(f, 0.0, 1.0);
}

double Progress::remaining_steps(const Clock& clock) const {
  double steps = clock.dt > 0.0 ? std::max(model_.run.end_time - clock.time, 0.0) / clock.dt : 0.0;
  if (model_.run.max_steps) steps = std::min(steps, static_cast<double>(*model_.run.max_steps - clock.step));
  return std::max(steps, 0.0);
}

void Progress::report(const Clock& clock, const Totals& totals, bool last) {
  const auto now = std::chrono::steady_clock::now();
  const double since = std::chrono::duration<double>(now - last_print_).count();
  if (!last && printed_ && since < model_.run.progress_interval) return;
  if (!last && !printed_ && since < model_.run.progress_interval && clock.step != start_.step) return;
  // Wall time per step over the steps since the last line (the set-up before the first step is not
  // a step's cost); before the first interval, over the whole run so far.
  const long long steps_since = clock.step - last_step_;
  const double per_step = steps_since > 0 ? since / static_cast<double>(steps_since) : -1.0;
  last_print_ = now;
  last_step_ = clock.step;
  printed_ = true;
  const double wall = elapsed();
  const double eta = per_step >= 0.0 && fraction(clock) > 0.0 ? per_step * remaining_steps(clock) : -1.0;
  char line[256];
  std::snprintf(line, sizeof line, "step %8lld  t %.3e s %5.1f%%  dt %.2e s  wall %s  ETA %s  dE/E %+.1e",
                static_cast<long long>(clock.step), clock.time, 100.0 * clock.time / model_.run.end_time, clock.dt,
                hms(wall).c_str(), last ? "00:00:00" : hms(eta).c_str(), totals.energy_error);
  log_info(line);
}

}  // namespace hvi::driver
