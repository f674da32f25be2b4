// The Flanagan-Belytschko one-point hexahedron (thesis 3.2.4, "reduced integration") with viscous or
// stiffness hourglass control.
#include <cmath>

#include "element_kernels.hpp"
#include "hvi/fem/bulk_viscosity.hpp"
#include "hvi/fem/hex_hourglass.hpp"
#include "hvi/fem/hex_kinematics.hpp"

namespace hvi::fem {

// The hourglass forces for velocities v on configuration (x, shape, V) and the work done on the
// hourglass control over the step. Both forms keep their last generalised forces Q (`stored`): the
// work is the trapezoid (Q^{n-1} + Q^n)/2 . g dt, which is what the leapfrog's kinetic energy loses
// to forces applied at t^{n-1} and t^n (second order; Q^n . g dt alone would be first order for the
// viscous form, whose force lags the velocity by half a step). For the stiffness form it is also
// exactly the change of the stored energy Q^2 / (2 a_s) while a_s is constant; previous_stiffness
// is a_s of the last step, which scales the carried Q when the stiffness falls, and L (the step's
// velocity gradient) turns the carried Q with the element's spin first (hex_hourglass.hpp).
double add_hourglass_control(const ElementStep& step, const HourglassShape& shape, double volume, double density,
                             double sound_speed, double previous_stiffness, const double* L, double* stored,
                             HexVectors& force) {
  const double coefficient = step.settings.hourglass_coefficient;
  if (coefficient == 0.0) return 0.0;
  double g[kHourglassComponents], Q[kHourglassComponents];
  calc_hourglass_rates(shape, step.v, g);
  if (step.settings.hourglass == deck::HourglassKind::Viscous) {
    const double a = viscous_hourglass_scale(coefficient, density, sound_speed, volume);
    for (int k = 0; k < kHourglassComponents; ++k) Q[k] = a * g[k];
  } else {
    const double a = stiffness_hourglass_scale(coefficient, density, sound_speed, volume);
    const double carry = stiffness_hourglass_carry(previous_stiffness, a);
    rotate_hourglass_forces(L, step.dt, stored);
    for (int k = 0; k < kHourglassComponents; ++k) Q[k] = carry * stored[k] + a * g[k] * step.dt;
  }
  double work = 0.0;
  for (int k = 0; k < kHourglassComponents; ++k) {
    work += 0.5 * (stored[k] + Q[k]) * g[k];
    stored[k] = Q[k];
  }
  add_hourglass_forces(shape, Q, force);
  return work * step.dt;
}

double last_stiffness_scale(const deck::FemSettings& fem, const ElementArrays& a, std::size_t e) {
  if (fem.hourglass != deck::HourglassKind::Stiffness) return 0.0;
  return stiffness_hourglass_scale(fem.hourglass_coefficient, a.mass[e] / a.volume[e], a.sound_speed[e], a.volume[e]);
}

ElementOutcome calc_one_point_hex(const ElementStep& step, const ElementArrays& a, std::size_t e) {
  ElementOutcome out;
  HexVectors B_mid, B;
  calc_volume_gradient(step.x_mid, B_mid);
  calc_volume_gradient(step.x, B);
  const double volume_mid = hex_volume(step.x_mid, B_mid);
  const double volume = hex_volume(step.x, B);
  if (!(volume_mid > 0.0) || !(volume > 0.0)) {
    out.inverted = true;
    return out;
  }
  double L[9];
  calc_velocity_gradient(B_mid, step.v, 1.0 / volume_mid, L);
  const double density = a.mass[e] / volume;
  const double length = characteristic_length(step.x, volume);
  const double trace = L[0] + L[4] + L[8];
  const deck::FemSettings& fem = step.settings;
  const double q = bulk_viscosity(fem.bulk_linear, fem.bulk_quadratic, density, a.sound_speed[e], length, trace);
  const double q_mid = 0.5 * (a.bulk_viscosity[e] + q);
  // Its material point: the first of the element's points in a set that stores 8 (B-bar bodies in the
  // model), copied to the other 7 so that every reader of the points sees this element's state.
  const std::size_t k = static_cast<std::size_t>(a.points) * e;
  const double c = advance_material_point(a, k, e, step, L, density, q_mid, length);
  if (a.points > 1) {
    const material::PointState state = a.load(k);
    for (int g = 1; g < a.points; ++g) a.store(k + g, state);
  }

  const double* s = a.stress_dev + 6 * k;
  const double p = a.pressure[k] + q;
  const double sigma[6] = {s[0] - p, s[1] - p, s[2] - p, s[3], s[4], s[5]};
  for (int I = 0; I < 8; ++I) out.force.x[I] = out.force.y[I] = out.force.z[I] = 0.0;
  add_stress_forces(B, sigma, 1.0, out.force);
  if (fem.hourglass_coefficient != 0.0) {
    HourglassShape shape;
    calc_hourglass_shape(step.x, B, volume, shape);
    out.hourglass_work = add_hourglass_control(step, shape, volume, density, c, last_stiffness_scale(fem, a, e), L,
                                               a.hourglass_stress + 12 * e, out.force);
  }

  out.failed = a.failed[k] != 0;
  out.plastic_strain = a.plastic_strain[k];
  keep_element_state(a, e, fem, volume, c, q, length, trace, out);
  return out;
}

}  // namespace hvi::fem
