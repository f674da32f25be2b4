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
  active.assign(list.pair_count(), kPairFull);
  std::size_t reduced = 0;
  const auto failed = in.failed;
  for (std::size_t a = 0; a < in.n_owned; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      active[k] = pair_sides(failed[a], failed[list.neighbours[k]], in.failed_carry_compression);
      if (active[k] != kPairFull) ++reduced;
    }
  if (!in.visibility) return reduced;

  // The failed neighbours of every owned row, from the half list seen from both ends (complete for
  // owned rows: each of their pairs is listed under one of the two). Only pairs of two intact
  // particles can be hidden: a pair with a failed end already carries compression only.
  std::vector<std::vector<std::int32_t>> failed_near(in.n_owned);
  for (std::size_t a = 0; a < in.n_owned; ++a)
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      const std::int32_t b = list.neighbours[k];
      if (failed[b]) failed_near[a].push_back(b);
      if (failed[a] && static_cast<std::size_t>(b) < in.n_owned) failed_near[b].push_back(static_cast<std::int32_t>(a));
    }
  const double* x = in.position.data();
  for (std::size_t a = 0; a < in.n_owned; ++a) {
    if (failed_near[a].empty()) continue;
    for (std::int32_t k = list.offsets[a]; k < list.offsets[a + 1]; ++k) {
      const std::int32_t c = list.neighbours[k];
      if (failed[a] != Intact || failed[c] != Intact) continue;
      for (const std::int32_t b : failed_near[a]) {
        const double r = 0.5 * in.spacing[b];
        if (in_shadow(&x[3 * a], &x[3 * b], r, &x[3 * c]) || in_shadow(&x[3 * c], &x[3 * b], r, &x[3 * a])) {
          active[k] = kPairCut;
          ++reduced;
          break;
        }
      }
    }
  }
  return reduced;
}

}  // namespace hvi::sph
