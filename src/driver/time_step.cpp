#include "hvi/driver/time_step.hpp"

#include <algorithm>
#include <string>

#include "hvi/core/error.hpp"

namespace hvi::driver {

double decide_time_step(StepLimits& limits, double bound, double time, double end_time, std::int64_t step,
                        MPI_Comm comm) {
  double all[3] = {limits.particles, limits.elements, limits.coupling};
  MPI_Allreduce(MPI_IN_PLACE, all, 3, MPI_DOUBLE, MPI_MIN, comm);
  limits = {all[0], all[1], all[2]};
  const double limit = std::min({all[0], all[1], all[2]});
  if (!(limit > 0.0) || std::isnan(limit))
    throw NumericalError("the time step limit is " + std::to_string(limit) + " at step " + std::to_string(step) +
                         " (t = " + std::to_string(time) + " s): a sound speed or an element size is not physical");
  double dt = std::min(limit, bound);
  const double remaining = end_time - time;
  if (remaining > 0.0) dt = std::min(dt, remaining);  // land on end_time exactly
  return dt;
}

}  // namespace hvi::driver
