#pragma once
// The material-point update shared by particles and (later) elements: given the velocity gradient
// over a step and the new density, advance stress, pressure, energy and history variables.
// Pure function of one point's state (docs/design.md "Layers"): no MPI, no containers.
#include "hvi/material/damage.hpp"
#include "hvi/material/radial_return.hpp"

namespace hvi::material {

struct PointState {
  double density = 0.0;           // in: old density (rho^{n-1}); out: new density
  double internal_energy = 0.0;   // specific, J/kg
  double pressure = 0.0;
  Voigt6 stress_dev{};
  double plastic_strain = 0.0;
  double plastic_strain_rate = 0.0;
  double temperature = 293.0;
  DamageState damage;
  double burn_fraction = 0.0;     // explosives: F of 4.1.28
  bool failed = false;            // in/out: a failed point carries no deviatoric stress and no tension
};

// What the point needs to know about where and when it is.
struct PointContext {
  double time = 0.0;              // t^n, the end of the step
  double lighting_time = HUGE_VAL;// explosives: when the detonation front reaches the point
  double spacing = 0.0;           // the point's size: the width of the programmed-burn front
  // The internal energy is advanced elsewhere (SPH's compatible update, sph/pair_work.hpp): the
  // update leaves it as it is and takes the pressure from it.
  bool energy_from_pairs = false;
  // The point's initial size, which does not shrink as the point is crushed: the h of the regularised
  // failure strain (damage.hpp). Element V0^(1/3), particle spacing; 0: none (hvi material).
  double size = 0.0;
};

// Advances `state` over dt with velocity gradient L (row-major L_ij = dv_i/dx_j, taken at the
// middle of the step) to `new_density`:
//  - deviator: Jaumann rate s' = 2 G_eff dev(D) + W s - s W with G_eff = C_D (E(T)/E0) G, then the
//    radial return onto C_D q(eps_p, rate, T) (C_D: damage coupling, 2.3.27);
//  - energy: de = (1/rho_mid) s_mid : D dt - p_mid d(1/rho), trapezoidal in s and p, solved in closed
//    form for p^{n+1} because p = F (A(rho) + B(rho) e) (see eos.hpp; F the burn fraction of an
//    explosive, 1 otherwise) — the LS-DYNA update; with context.energy_from_pairs, e stays and
//    p = F (A + B e) at the new density;
//  - temperature: T += taylor_quinney * (plastic work) / specific_heat (4.1.4);
//  - damage accumulation and failure (damage.hpp); a failed point keeps no deviator and no tension.
// Returns the new longitudinal sound speed sqrt(c_bulk^2 + 4 G_eff/(3 rho)).
double update_material_point(const MaterialModel& model, const double* L, double dt, double new_density,
                             const PointContext& context, PointState& state);

// Longitudinal (P-wave) sound speed of a point at (rho, e): the signal speed for the time step.
double longitudinal_sound_speed(const MaterialModel& model, double rho, double e);

}  // namespace hvi::material
