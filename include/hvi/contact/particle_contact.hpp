#pragma once
// Penalty contact between the particles of two SPH bodies (thesis 4.2.9-4.2.10, LS-DYNA's SPH-to-SPH
// coupling). Two particles a, b of bodies in a penalty pair closer than the contact distance
//   d_c = r_a + r_b,  r_a = min(contact_distance x s_a / 2 (or x h_a / 2, deck distance_basis), cap_a),
// are pushed apart along n = (x_a - x_b)/|x_a - x_b| by a spring-dashpot (4.2.9-4.2.10):
//   f_n = max(0, k (d_c - d) - c v_n),  k = penalty_scale x K_ab x (s_a + s_b)/2,
//   c = damping x 2 sqrt(k m*),  m* = m_a m_b / (m_a + m_b),  v_n = (v_a - v_b) . n,
// with K_ab = 2 K_a K_b / (K_a + K_b) the harmonic mean of the two materials' wave moduli rho0 c^2:
// the stiffness of a column of the particles' material of cross-section s^2 and length s (as a
// wall's, walls.hpp), so the spring's frequency is about sqrt(2 penalty_scale) c / s. The normal
// force never pulls (no adhesion: the bodies separate as soon as they move apart). Coulomb
// friction opposes the tangential relative velocity with at most friction x f_n, and never more than
// stops the relative sliding of the pair within the kick. cap_a is half the distance at t = 0 from a
// to the nearest particle of a body it is in penalty contact with: bodies placed closer than the
// contact distance start in contact without force (LS-DYNA's "ignore initial penetration"), and a
// pair only pushes once it comes closer than it started.
//
// The pairs come from a half neighbour list (sph/neighbour_list.hpp) holding only the candidate pairs
// of penalty body pairs: the SPH sums never see them, so the two bodies are free surfaces to each
// other's kernels. The force on b is exactly minus the force on a (the same expression in a and b).
// Pure: no MPI; the caller sums the pair forces over the ranks.
#include <cstddef>
#include <cstdint>
#include <span>
#include <vector>

#include "hvi/deck/model.hpp"
#include "hvi/sph/neighbour_list.hpp"

namespace hvi::contact {

struct ParticleContactInput {
  std::span<const double> position;            // [3 n_total] at t^n
  std::span<const double> velocity;            // [3 n_total] at t^{n-1/2}
  std::span<const double> mass;
  std::span<const double> spacing;             // initial particle spacing s
  std::span<const double> smoothing_length;
  std::span<const double> density;             // current rho (the overlap check's volumes m / rho)
  std::span<const std::int32_t> body;
  std::span<const std::int32_t> material;
  std::span<const std::uint8_t> failed;        // sph::ParticleFailure: a removed particle takes part in no contact
  std::span<const double> wave_modulus;        // per material: rho0 c^2
  std::span<const double> cap;                 // [n_total] cap_a (HUGE_VAL: none)
  std::size_t n_owned = 0;
  const sph::NeighbourList* list = nullptr;    // the candidate pairs
  // The pairs' settings: pair_of[a * bodies + b] indexes `pairs` (-1: none) for body indices a, b.
  std::span<const int> pair_of;
  int bodies = 0;
  std::span<const deck::ContactPair> pairs;
  double dt_kick = 0.0;                        // the longest kick the force acts over (friction cap)
};

struct ParticleContactResult {
  // max over the owned particles a of sqrt(2 sum_b k_ab / m_a): a bound on the angular frequency of
  // the contact springs (Gershgorin), for the time step.
  double stiffest_frequency = 0.0;
  std::size_t touching = 0;                    // pairs with a force
  // Per entry of `pairs`: the force on the owned particles of its first body from its second (N).
  std::vector<std::array<double, 3>> pair_force;
};

// Adds the contact forces to `force` ([3 n_total]; rows >= n_owned are scratch).
ParticleContactResult calc_particle_contact_forces(const ParticleContactInput& in, std::span<double> force);

// At t = 0, per entry of `pairs`: the owned particles inside the other body, and an estimate of the
// deepest overlap of the two bodies' surfaces (m). Inside means the other body's colour, its kernel
// sum of volume C(x_a) = sum_b V_b W(x_a - x_b, h_b) (cubic spline, whatever the deck's kernel), is
// above kInsideColour: it is 1/2 on a lattice's surface (half a spacing outside its last layer) and
// 0.23 where the particle of a body placed touching it sits, on any lattice offset. The depth is
// that of the particle's centre, (C - 1/2) / kColourSlope other spacings (C rises 0.54 per spacing
// across the surface), plus its own half spacing; C saturates about a spacing inside, so deeper
// overlaps read as about a spacing (driver/setup_checks.hpp). `close` counts the owned particles
// that start within the pair's contact distance of the other body without being inside it: their
// distance is capped (cap_particle_contact_radii), so they start without force.
struct ParticleOverlap {
  std::int64_t count = 0;
  double depth = 0.0;
  std::int64_t close = 0;
};
inline constexpr double kInsideColour = 0.5;
inline constexpr double kColourSlope = 0.54;
std::vector<ParticleOverlap> find_particle_overlaps(const ParticleContactInput& in);

// At t = 0: cap[a] = half the distance from owned row a to its nearest listed partner in a penalty
// pair (HUGE_VAL without one). The caller delivers the owned values to the ghosts.
void cap_particle_contact_radii(const ParticleContactInput& in, std::span<double> cap);

}  // namespace hvi::contact
