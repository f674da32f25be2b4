#include "hvi/sph/pair_work.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/sph/kernels.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace hvi::sph {

namespace {

// u . (P g) for a row-major 3x3 P.
inline double project(const double* P, const double* g, const double* u) {
  return u[0] * (P[0] * g[0] + P[1] * g[1] + P[2] * g[2]) + u[1] * (P[3] * g[0] + P[4] * g[1] + P[5] * g[2]) +
         u[2] * (P[6] * g[0] + P[7] * g[1] + P[8] * g[2]);
}

template <class Kernel>
void pair_work_loop(bool corrected, const PairWorkInput& in, double first, double second, const PairWorkOutput& out) {
  const KinematicsInput& kin = in.kinematics;
  const double* x = kin.position.data();
  const double* m = kin.mass.data();
  const double* h = kin.smoothing_length.data();
  const double* rho = kin.density.data();
  const double* P = in.pair_stress.data();
  const double* pi = in.pair_viscosity.data();
  const double* kv = in.kick_velocity.data();
  const std::int32_t* offsets = kin.list->offsets.data();
  const std::int32_t* nbr = kin.list->neighbours.data();
  const std::uint8_t* active = kin.pair_active.empty() ? nullptr : kin.pair_active.data();
  double* e1 = out.first.data();
  double* e2 = out.second.data();
  std::fill(out.first.begin(), out.first.end(), 0.0);
  std::fill(out.second.begin(), out.second.end(), 0.0);
  constexpr double reach = Kernel::support;
  for (std::size_t a = 0; a < kin.n_owned; ++a) {
    double sum1 = 0.0, sum2 = 0.0;
    for (std::int32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
      const std::uint8_t sides = active ? active[k] : kPairFull;
      if (sides == kPairCut) continue;
      const std::int32_t b = nbr[k];
      const double d[3] = {x[3 * a] - x[3 * b], x[3 * a + 1] - x[3 * b + 1], x[3 * a + 2] - x[3 * b + 2]};
      const double hab = 0.5 * (h[a] + h[b]);
      const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
      if (r2 >= reach * reach * hab * hab) continue;  // as the force loop
      const double f = kernel_gradient_factor<Kernel>(std::sqrt(r2), hab);
      const double g[3] = {f * d[0], f * d[1], f * d[2]};
      const double sa = sides & kPairSideA ? 1.0 : 0.0, sb = sides & kPairSideB ? 1.0 : 0.0;
      const double scale = corrected ? 1.0 / (rho[a] * rho[b]) : 1.0;
      const double* va = kv + 6 * a;
      const double* vb = kv + 6 * b;
      const double u1[3] = {va[0] - vb[0], va[1] - vb[1], va[2] - vb[2]};
      const double u2[3] = {va[3] - vb[3], va[4] - vb[4], va[5] - vb[5]};
      const double viscous1 = 0.5 * pi[k] * (g[0] * u1[0] + g[1] * u1[1] + g[2] * u1[2]);
      const double viscous2 = 0.5 * pi[k] * (g[0] * u2[0] + g[1] * u2[1] + g[2] * u2[2]);
      const double* Pa = P + 9 * a;
      const double* Pb = P + 9 * b;
      // The stress term of each side that acts, and half the viscous one (pair_work.hpp).
      const double wa1 = viscous1 - (sa > 0.0 ? scale * project(Pa, g, u1) : 0.0);
      const double wa2 = viscous2 - (sa > 0.0 ? scale * project(Pa, g, u2) : 0.0);
      const double wb1 = viscous1 - (sb > 0.0 ? scale * project(Pb, g, u1) : 0.0);
      const double wb2 = viscous2 - (sb > 0.0 ? scale * project(Pb, g, u2) : 0.0);
      sum1 += m[b] * wa1;
      sum2 += m[b] * wa2;
      e1[b] += first * m[a] * wb1;
      e2[b] += second * m[a] * wb2;
    }
    e1[a] += first * sum1;
    e2[a] += second * sum2;
  }
}

}  // namespace

void calc_pair_work_for_particles(deck::KernelKind kernel, PairForm form, const PairWorkInput& in, double first,
                                  double second, const PairWorkOutput& out) {
  const bool corrected = form == PairForm::Corrected;
  switch (kernel) {
    case deck::KernelKind::CubicSpline: pair_work_loop<CubicSpline>(corrected, in, first, second, out); return;
    case deck::KernelKind::WendlandC2: pair_work_loop<WendlandC2>(corrected, in, first, second, out); return;
    case deck::KernelKind::QuinticSpline: pair_work_loop<QuinticSpline>(corrected, in, first, second, out); return;
  }
}

}  // namespace hvi::sph
