#include "hvi/sph/pair_work.hpp"

#include <algorithm>

#include "hvi/core/vec3.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace hvi::sph {

namespace {

// P g for a row-major 3x3 P.
inline void apply(const double* P, const double* g, double* out) {
  out[0] = P[0] * g[0] + P[1] * g[1] + P[2] * g[2];
  out[1] = P[3] * g[0] + P[4] * g[1] + P[5] * g[2];
  out[2] = P[6] * g[0] + P[7] * g[1] + P[8] * g[2];
}

}  // namespace

void calc_pair_work_for_particles(PairForm form, const PairWorkInput& in, double first, double second,
                                  const PairWorkOutput& out) {
  const bool corrected = form == PairForm::Corrected;
  const KinematicsInput& kin = in.kinematics;
  const double* x = kin.position.data();
  const double* m = kin.mass.data();
  const double* rho = kin.density.data();
  const double* P = in.pair_stress.data();
  const double* pi = in.pair_viscosity.data();
  const double* grad = in.pair_gradient.data();
  const double* kv = in.kick_velocity.data();
  const std::int32_t* offsets = kin.list->offsets.data();
  const std::int32_t* nbr = kin.list->neighbours.data();
  const std::uint8_t* active = kin.pair_active.empty() ? nullptr : kin.pair_active.data();
  double* e1 = out.first.data();
  double* e2 = out.second.data();
  std::fill(out.first.begin(), out.first.end(), 0.0);
  std::fill(out.second.begin(), out.second.end(), 0.0);
  for (const std::int32_t row : kin.list->visit) {  // key order, ghosts too (neighbour_list.hpp)
    const std::size_t a = static_cast<std::size_t>(row);
    double sum1 = 0.0, sum2 = 0.0;
    const double* va = kv + 6 * a;
    for (std::int32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
      const double f = grad[k];
      if (f == 0.0) continue;  // the force loop skipped it (cut, or beyond the kernel's support)
      const std::uint8_t sides = active ? active[k] : kPairFull;
      const std::int32_t b = nbr[k];
      const double g[3] = {f * (x[3 * a] - x[3 * b]), f * (x[3 * a + 1] - x[3 * b + 1]), f * (x[3 * a + 2] - x[3 * b + 2])};
      const double* vb = kv + 6 * b;
      const double u1[3] = {va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]};
      const double u2[3] = {va[3] - vb[3], va[4] - vb[4], va[5] - vb[5]};
      const double viscous1 = 0.5 * pi[k] * dot3(g, u1), viscous2 = 0.5 * pi[k] * dot3(g, u2);
      const double scale = corrected ? 1.0 / (rho[a] * rho[b]) : 1.0;
      // The stress term of each side that acts, and half the viscous one (pair_work.hpp).
      double wa1 = viscous1, wa2 = viscous2, wb1 = viscous1, wb2 = viscous2;
      double t[3];
      if (sides & kPairSideA) {
        apply(P + 9 * a, g, t);
        wa1 -= scale * dot3(t, u1);
        wa2 -= scale * dot3(t, u2);
      }
      if (sides & kPairSideB) {
        apply(P + 9 * b, g, t);
        wb1 -= scale * dot3(t, u1);
        wb2 -= scale * dot3(t, u2);
      }
      sum1 += m[b] * wa1;
      sum2 += m[b] * wa2;
      e1[b] += first * m[a] * wb1;
      e2[b] += second * m[a] * wb2;
    }
    e1[a] += first * sum1;
    e2[a] += second * sum2;
  }
}

}  // namespace hvi::sph
