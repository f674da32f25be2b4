#include "hvi/fem/bulk_viscosity.hpp"

#include <cmath>

namespace hvi::fem {

double bulk_viscosity(double linear, double quadratic, double density, double sound_speed, double length,
                      double volumetric_rate) {
  if (volumetric_rate >= 0.0) return 0.0;
  const double rate = volumetric_rate;
  return density * length * (quadratic * length * rate * rate - linear * sound_speed * rate);
}

double element_time_step(double linear, double quadratic, double sound_speed, double length,
                         double volumetric_rate) {
  const double Q = volumetric_rate < 0.0 ? linear * sound_speed - quadratic * length * volumetric_rate : 0.0;
  const double speed = Q + std::sqrt(Q * Q + sound_speed * sound_speed);
  return speed > 0.0 ? length / speed : HUGE_VAL;
}

}  // namespace hvi::fem
