#pragma once
// The one integrator of a run (thesis 3.2.11, central differences; docs/design.md "One coupled
// step"). Particles and FE nodes are two point sets that it advances the same way:
//   kick:  v^{n+1/2} = v^{n-1/2} + (dt^{n-1/2} + dt^{n+1/2})/2 a^n, in two half kicks with v^n
//          between them (everything reported at t^n is taken at v^n), prescribed velocity
//          components held by an impulse whose work is booked;
//   drift: x^{n+1} = x^n + dt^{n+1/2} v^{n+1/2}.
// a^n = acceleration + (force + wall force + coupling force + tie force) / (mass + tied mass), from
// whichever of those spans a set has. Rows that follow other points (tied particles, which move with their
// segment) are neither kicked nor drifted here, and their inertia is counted on the nodes they are
// tied to. Pure: no MPI; the caller reduces the sums.
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvi/driver/step_sums.hpp"

namespace hvi::driver {

struct PointSet {
  std::size_t n = 0;                           // owned rows [0, n)
  std::span<double> position;                  // [3 n] x^n (drift: to x^{n+1})
  std::span<double> velocity;                  // [3 n] v^{n-1/2} (kick: to v^{n+1/2})
  std::span<double> velocity_at_step;          // [3 n] out of the kick: v^n
  std::span<const double> mass;                // [n]
  std::span<const double> tied_mass;           // [n] mass of the particles tied to a node; empty: none
  std::span<const std::int32_t> tied_body;     // [n] the body those particles belong to (-1: none)
  std::span<const double> acceleration;        // [3 n] per unit mass (SPH pair forces); empty: none
  std::span<const double> force;               // [3 n] element forces; empty: none
  std::span<const double> wall_force;          // [3 n]; empty: none
  std::span<const double> coupling_force;      // [3 n] penalty contact forces; empty: none
  std::span<const double> tie_force;           // [3 n] nodes: the tied particles' forces; empty: none
  std::span<const std::uint8_t> fix_mask;      // [n] bit c: component c prescribed
  std::span<const double> fix_velocity;        // [3 n]
  std::span<const std::int32_t> body;          // [n]
  std::span<const std::uint8_t> failed;        // [n] particles; empty: none has failed
  std::span<const std::uint8_t> follows;       // [n] 1: a tied particle; empty: none
  std::span<double> internal_energy;           // [n] specific (particles); empty: none
  std::span<const double> heating_rate;        // [n] W/kg, with internal_energy
};

// Both half kicks (final: only the first, to v^n; nothing is advanced) and this rank's sums at t^n
// added to `sums`.
void kick_points(const PointSet& points, double first, double second, bool final, StepSums& sums);

// x += dt v over the rows that do not follow; false when a position is not finite.
bool drift_points(const PointSet& points, double dt);

}  // namespace hvi::driver
