#pragma once
// Which listed pairs interact, and through whose stress, once particles fail (thesis 3.3.5).
//
// A failed particle (ParticleFailure::Failed) carries no shear and no tension, but keeps its pressure
// in compression (material_point.hpp), as LS-DYNA's SPH and hvi's failed FE points do: comminuted
// material under a penetrator still carries load. A pair of a failed particle a and an intact b acts
// through a's stress only (side a): a's velocity gradient sees b, so a compresses when b pushes into
// it and its pressure pushes back on b; b's velocity gradient does not see a, so b's stress never acts
// across the crack and b sees a free surface there (its kernel correction makes that exact). Two
// failed particles interact fully, both compression-only. The thesis instead removes a failed
// particle from its neighbours' lists ("failure in SPH sets the stress of the failed particle to zero
// and removes it from the neighbour list of its neighbours"); that is what happens to a particle that
// expanded into vacuum (ParticleFailure::Removed) and, in the total-Lagrangian form (its bonds break)
// and the fluid form (whose pair term is a stress difference with no one-sided half), to any failed
// particle. With `visibility`, pairs of intact particles whose line of
// sight passes behind a failed particle are cut as well (the truncated-cone criterion of Fig. 3.9):
// a pair (a, c) is cut when a failed particle b lies between them and c is in the cone of b's
// shadow seen from a, or a in its shadow seen from c — a test symmetric in a and c that only
// involves particles within reach of both, so every rank takes the same decision for a pair.
#include <cstdint>
#include <span>
#include <vector>

#include "hvi/sph/neighbour_list.hpp"

namespace hvi::sph {

// The `failed` column of the particles.
enum ParticleFailure : std::uint8_t {
  Intact = 0,
  Failed = 1,   // damage or spall: compression only
  Removed = 2,  // expanded into vacuum ([sph] vacuum_density_ratio): in no pair, no contact
};

// A pair's flags: which of its two particles' stresses act through it (a: the row the pair is listed
// under, b: the neighbour). Cut: no interaction at all (neither stress nor viscosity).
inline constexpr std::uint8_t kPairCut = 0, kPairSideA = 1, kPairSideB = 2, kPairFull = 3;

struct PairActivityInput {
  std::span<const double> position;        // [3 n_total]
  std::span<const double> spacing;         // [n_total]: a failed particle's shadow has radius spacing/2
  std::span<const std::uint8_t> failed;    // [n_total]
  const NeighbourList* list = nullptr;
  bool visibility = false;
  // false (the total-Lagrangian and fluid forms): any failed particle is cut from its pairs.
  bool failed_carry_compression = true;
};

// Fills `active` (one kPair* per listed pair). Returns the number of pairs that are not kPairFull.
std::size_t compute_pair_activity(const PairActivityInput& in, std::vector<std::uint8_t>& active);

}  // namespace hvi::sph
