#include "hvi/sph/pair_activity.hpp"

#include <cmath>

namespace hvi::sph {

namespace {

// Is `target` in the shadow that the sphere of radius r around `blocker` casts seen from `eye`:
// beyond the blocker along the line of sight and inside the cone from the eye through the sphere?
bool in_shadow(const double* eye, const double* blocker, double r, const double* target) {
  const double u[3] = {blocker[0] - eye[0], blocker[1] - eye[1], blocker[2] - eye[2]};
  const double w[3] = {target[0] - eye[0], target[1] - eye[1], target[2] - eye[2]};
  const double uu = u[0] * u[0] + u[1] * u[1] + u[2] * u[2];
  if (uu <= 0.0) return false;
  const double along = (w[0] * u[0] + w[1] * u[1] + w[2] * u[2]) / std::sqrt(uu);  // projection on u
  const double distance = std::sqrt(uu);
  if (along <= distance) return false;
  const double ww = w[0] * w[0] + w[1] * w[1] + w[2] * w[2];
  const double off_axis2 = std::max(ww - along * along, 0.0);
  const double cone = r * along / distance;  // the cone's radius at the target's depth
  return off_axis2 < cone * cone;
}

// The flags of a pair of a (listed row) and b from their failure states.
std::uint8_t pair_sides(std::uint8_t a, std::uint8_t b, bool failed_carry_compression) {
  if (a == Intact && b == Intact) return kPairFull;
  if (a == Removed || b == Removed || !failed_carry_compression) return kPairCut;
  if (a == Failed && b == Failed) return kPairFull;
  return a == Failed ? kPairSideA : kPairSideB;
}

}  // namespace

std::size_t compute_pair_activity(const PairActivityInput& in, std::vector<std::uint8_t>& active) {
  const NeighbourList& list = *in.list;
  const std::size_t rows = list.rows();
  active.assign(list.pair_count(), kPairFull);
  std::size_t reduced = 0;
  const auto failed = in.failed;
  for (std::size_t a = 0; a < rows; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      active[k] = pair_sides(failed[a], failed[list.neighbours[k]], in.failed_carry_compression);
      if (active[k] != kPairFull) ++reduced;
    }
  if (!in.visibility) return reduced;

  // The failed neighbours of every row, from the half list seen from both ends: complete for owned
  // rows (each of their pairs is listed under one of the two ends), and for a ghost row its failed
  // owned neighbours. Only pairs of two intact particles can be hidden: a pair with a failed end
  // already carries compression only. A pair looks past the failed neighbours of either end: a
  // blocker lies between the two, so it is a neighbour of the owned end too, and the decision is the
  // same on any partition.
  std::vector<std::vector<std::int32_t>> failed_near(rows);
  for (std::size_t a = 0; a < rows; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      const std::int32_t b = list.neighbours[k];
      if (failed[b]) failed_near[a].push_back(b);
      if (failed[a]) failed_near[b].push_back(static_cast<std::int32_t>(a));
    }
  const double* x = in.position.data();
  const auto hidden_by = [&](std::size_t a, std::size_t c, std::span<const std::int32_t> blockers) {
    for (const std::int32_t b : blockers) {
      const double r = 0.5 * in.spacing[b];
      if (in_shadow(&x[3 * a], &x[3 * b], r, &x[3 * c]) || in_shadow(&x[3 * c], &x[3 * b], r, &x[3 * a])) return true;
    }
    return false;
  };
  for (std::size_t a = 0; a < rows; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      const std::size_t c = static_cast<std::size_t>(list.neighbours[k]);
      if (failed[a] != Intact || failed[c] != Intact) continue;
      if (hidden_by(a, c, failed_near[a]) || hidden_by(a, c, failed_near[c])) {
        active[k] = kPairCut;
        ++reduced;
      }
    }
  return reduced;
}

}  // namespace hvi::sph
