#pragma once
// The one place a run's time step is decided (docs/design.md "One coupled step"). After the pass at
// t^n (particle sums, element pass, coupling phase), each rank states what limits dt^{n+1/2} there;
// the step is the smallest limit over all ranks, at most `bound`, and lands on the end time:
//   particles: Monaghan's CFL with the viscosity and the volume change (thesis 3.3), of this pass;
//   elements:  cfl times the smallest element step (3.2.17, bulk viscosity included), of this pass;
//   coupling:  cfl times 2/omega of the stiffest penalty spring in contact now (walls, particle
//              pairs), so a contact is resolved by the step it acts over;
//   bound:     the growth limit over dt^{n-1/2}, or on the first step the estimate of the initial
//              state (FE: a tenth of the rest-state element limit).
#include <mpi.h>

#include <cmath>
#include <cstdint>

#include "hvi/deck/model.hpp"

namespace hvi::driver {

// The time step may grow by at most this factor from one step to the next, so that a point whose
// surroundings change abruptly (a shock arriving in cold material) is not overrun.
inline constexpr double kMaxStepGrowth = 1.2;

struct StepLimits {
  double particles = HUGE_VAL;
  double elements = HUGE_VAL;
  double coupling = HUGE_VAL;
};

// The largest step the next decision may take after a step dt_prev (0: none yet, then `first`).
inline double step_bound(double dt_prev, double first) { return dt_prev > 0.0 ? kMaxStepGrowth * dt_prev : first; }

// dt^{n+1/2} from every rank's limits; `limits` goes in as this rank's and comes out as the smallest
// over all ranks (what hvi check reports). Collective (one MPI_Allreduce). Throws NumericalError when
// the smallest limit is not a positive finite number.
double decide_time_step(StepLimits& limits, double bound, double time, double end_time, std::int64_t step,
                        MPI_Comm comm);

// Monaghan's CFL condition with the viscosity included (thesis 3.2/3.3):
// dt_a = cfl h_a / (c_a + 1.2 (alpha c_a + beta max_b mu_ab)).
inline double particle_time_step(double cfl, double h, double c, double mu, const deck::ArtificialViscosity& visc) {
  return cfl * h / (c + 1.2 * (visc.alpha * c + visc.beta * mu));
}

// The stability limit cfl * 2 / omega of a penalty spring of angular frequency omega (HUGE_VAL for 0).
inline double spring_step_limit(double cfl, double omega) { return omega > 0.0 ? cfl * 2.0 / omega : HUGE_VAL; }

}  // namespace hvi::driver
