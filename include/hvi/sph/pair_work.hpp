#pragma once
// The compatible energy update (Owen, J. Comput. Phys. 2014; as Spheral's): the internal energy a
// particle gains over a half kick is the work its pair forces do against the relative motion of the
// pair at the velocities the kick really gives, instead of its stress power sigma : D / rho taken
// from the velocity gradient of the step before. Kinetic plus internal energy is then exact to
// round-off across every kick, in shocks and detonations too, where the material update's energy
// is first order in dt (docs/measurements.md "Energy in shocks").
//
// Over a half kick of length tau with mean velocities vbar (the mean of its start and end values),
// the symmetric pair force on a (particle_rates.hpp) is m_a m_b (t_ab - Pi_ab grad_a W_ab) with
// t_ab = (s_a P_a + s_b P_b) grad_a W_ab / (rho_a rho_b) (corrected; 1 instead of 1/(rho_a rho_b) in
// the plain form, P = sigma B or sigma / rho^2), and its power into the pair's kinetic energy is
// that force times u = vbar_a - vbar_b. The pair's internal energy loses it, shared as the
// material update would: each particle takes the work of its own stress term, half the viscous one:
//   de_a = -tau m_b (s_a P_a grad_a W_ab . u / (rho_a rho_b) - Pi_ab grad_a W_ab . u / 2)
//   de_b = -tau m_a (s_b P_b grad_a W_ab . u / (rho_a rho_b) - Pi_ab grad_a W_ab . u / 2).
// Summed over a, that is tau (sigma_a : L_a(vbar) / rho_a + the viscous heating): the material
// update's energy equation, with the kick's own velocities at the configuration of the forces.
#include <span>

#include "hvi/sph/particle_rates.hpp"

namespace hvi::sph {

struct PairWorkInput {
  KinematicsInput kinematics;              // as in the force pass (its velocity, h and kernel are not used)
  std::span<const double> pair_stress;     // [9 n_total] as in the force pass
  std::span<const double> pair_viscosity;  // [listed pairs] Pi_ab of the force pass
  std::span<const double> pair_gradient;   // [listed pairs] its kernel gradient factor f (0: no pair)
  // [6 n_total] per row: the mean velocity over the first half kick (v^{n-1/2} to v^n), then over the
  // second (v^n to v^{n+1/2}); ghosts too.
  std::span<const double> kick_velocity;
};

struct PairWorkOutput {
  std::span<double> first;   // [n_total] J/kg gained over the first half kick (rows >= n_owned: scratch)
  std::span<double> second;  // [n_total] over the second
};

// first, second: the two half kicks' lengths (s). Only the symmetric forms (Plain, Corrected).
void calc_pair_work_for_particles(PairForm form, const PairWorkInput& in, double first, double second,
                                  const PairWorkOutput& out);

}  // namespace hvi::sph
