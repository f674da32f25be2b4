#pragma once
// Rigid planar walls (docs/deck.md [[wall]]) acting on particles through a penalty force (thesis 4.2):
// a particle of contact radius r (half its spacing, see contact_radius below) at signed distance d
// from the plane penetrates by delta = r - d; the wall pushes back with k delta along the normal,
// k = penalty * rho0 c^2 * s
// (the stiffness of a column of the particle's own material with the particle's cross-section
// s^2 and length s, so the penalty oscillation is sqrt(penalty) times the particle's wave
// frequency c/s). The stored penalty energy 1/2 k delta^2 is the "contact_energy" of history.csv.
// Coulomb friction opposes the tangential velocity with at most friction * |f_n|, and never more
// than what stops the tangential motion within the step; its (negative) work is external work.
#include <cstdint>
#include <span>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::contact {

struct WallInput {
  std::span<const double> position;        // [3 n] at t^n
  std::span<const double> velocity;        // [3 n] at t^{n-1/2}
  std::span<const double> mass;
  std::span<const double> spacing;         // particle spacing s
  std::span<const double> contact_radius;  // r
  std::span<const std::int32_t> material;
  std::span<const double> wave_modulus;    // per material: rho0 c^2 at the reference state
  std::size_t n = 0;
  double dt_kick = 0.0;                    // the velocity update's time step (dt^n)
  double next_step = 0.0;                  // the longest the next step can be (s)
};

struct WallResult {
  double contact_energy = 0.0;             // penalty energy stored at t^n
  double friction_power = 0.0;             // sum f_t . v (W), for the external work
  double stiffest_frequency = 0.0;         // max sqrt(k/m) of the particles in contact or reaching it
                                           // within next_step (for the time step)
  std::vector<double> normal_force;        // per wall, total |f_n| (N)
};

// The contact radius of a particle at x with spacing s: s/2, or less where the particle starts
// closer to a wall than that (a body placed against a wall starts in contact, not penetrating:
// LS-DYNA's "ignore initial penetration").
double contact_radius(const std::vector<deck::Wall>& walls, const double* x, double spacing);

// Adds wall forces to `force` ([3 n], N).
WallResult calc_wall_forces_for_particles(const std::vector<deck::Wall>& walls, const WallInput& in,
                                          std::span<double> force);

}  // namespace hvi::contact
