#include "hvi/sph/particle_rates.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>

#include "hvi/sph/kernels.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace hvi::sph {

namespace {

// The moment matrix M is the identity inside a regular distribution, about 1/2 across a free surface
// (corners ~0.21), and V/h^3 times that where the particles' volumes no longer match their smoothing
// length (expanding explosion products). An eigenvalue below this fraction of the mean one means the
// particle has (almost) no neighbours in that direction (a thin sheet, an isolated pair); the
// inverse then uses the clamped eigenvalue, so the correction stays exact in the directions it can
// see and bounded in the others.
constexpr double kMinMomentEigenvalueRatio = 0.2;

template <class Fn>
void with_kernel(deck::KernelKind kind, Fn&& fn) {
  switch (kind) {
    case deck::KernelKind::CubicSpline: fn(CubicSpline{}); return;
    case deck::KernelKind::WendlandC2: fn(WendlandC2{}); return;
    case deck::KernelKind::QuinticSpline: fn(QuinticSpline{}); return;
  }
}

template <class Fn>
void with_form(PairForm form, Fn&& fn) {
  switch (form) {
    case PairForm::Plain: fn(std::integral_constant<PairForm, PairForm::Plain>{}); return;
    case PairForm::Corrected: fn(std::integral_constant<PairForm, PairForm::Corrected>{}); return;
    case PairForm::Fluid: fn(std::integral_constant<PairForm, PairForm::Fluid>{}); return;
  }
}

// Accumulates T = sum_b w_b (v_b - v_a) (x) grad_a W_ab ([9] per row) and, for the corrected form,
// M = sum_b V_b grad_a W_ab (x) (x_b - x_a) ([6] per row, symmetric). Weights: plain m_b (L = T/rho_a),
// corrected V_b = m_b / rho_b.
template <class Kernel, PairForm Form>
void velocity_gradient_loop(const KinematicsInput& in, double* T, double* M) {
  constexpr bool corrected = Form == PairForm::Corrected;
  const double* x = in.position.data();
  const double* v = in.velocity.data();
  const double* m = in.mass.data();
  const double* h = in.smoothing_length.data();
  const double* rho = in.density.data();
  const std::int32_t* offsets = in.list->offsets.data();
  const std::int32_t* nbr = in.list->neighbours.data();
  const std::uint8_t* active = in.pair_active.empty() ? nullptr : in.pair_active.data();
  const std::uint8_t* solid = in.solid.empty() ? nullptr : in.solid.data();
  constexpr double reach = Kernel::support;
  // Every row in key order, ghosts too (neighbour_list.hpp): the sums have the same bits on any
  // partition.
  for (const std::int32_t row : in.list->visit) {
    const std::size_t a = static_cast<std::size_t>(row);
    const double xa = x[3 * a], ya = x[3 * a + 1], za = x[3 * a + 2];
    const double vxa = v[3 * a], vya = v[3 * a + 1], vza = v[3 * a + 2];
    const double ha = h[a];
    const double wa = corrected ? m[a] / rho[a] : m[a];
    double ta[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
    double ma[6] = {0, 0, 0, 0, 0, 0};
    for (std::int32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
      const std::uint8_t sides = active ? active[k] : kPairFull;
      if (sides == kPairCut) continue;
      const std::int32_t b = nbr[k];
      const double dx = xa - x[3 * b], dy = ya - x[3 * b + 1], dz = za - x[3 * b + 2];
      const double hab = 0.5 * (ha + h[b]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= reach * reach * hab * hab) continue;  // listed within the skin only
      const double f = kernel_gradient_factor<Kernel>(std::sqrt(r2), hab);
      const double gx = f * dx, gy = f * dy, gz = f * dz;  // grad_a W_ab
      // A side whose stress does not act through the pair does not see the other particle.
      double sa = sides & kPairSideA ? 1.0 : 0.0, sb = sides & kPairSideB ? 1.0 : 0.0;
      // Nor does a solid see a neighbour without strength (KinematicsInput::solid).
      if (solid && solid[a] != solid[b]) (solid[a] ? sa : sb) = 0.0;
      const double ux = v[3 * b] - vxa, uy = v[3 * b + 1] - vya, uz = v[3 * b + 2] - vza;  // v_b - v_a
      const double o[9] = {ux * gx, ux * gy, ux * gz, uy * gx, uy * gy, uy * gz, uz * gx, uz * gy, uz * gz};
      const double wb = sa * (corrected ? m[b] / rho[b] : m[b]), wab = sb * wa;
      double* tb = T + 9 * b;
      for (int c = 0; c < 9; ++c) {
        ta[c] += wb * o[c];
        tb[c] += wab * o[c];
      }
      if constexpr (corrected) {
        // grad_a W_ab (x) (x_b - x_a) = -f d (x) d with d = x_a - x_b: symmetric, the same for b.
        const double g[6] = {-f * dx * dx, -f * dy * dy, -f * dz * dz, -f * dy * dz, -f * dx * dz, -f * dx * dy};
        double* mb = M + 6 * b;
        for (int c = 0; c < 6; ++c) {
          ma[c] += wb * g[c];
          mb[c] += wab * g[c];
        }
      }
    }
    for (int c = 0; c < 9; ++c) T[9 * a + c] += ta[c];
    if constexpr (corrected)
      for (int c = 0; c < 6; ++c) M[6 * a + c] += ma[c];
  }
}

// B = M^-1 when M is well conditioned, else the inverse with its small eigenvalues clamped to
// kMinMomentEigenvalueRatio times the mean one; the identity without neighbours. Stored as
// symmetric Voigt 6.
void correction_from_moments(const double* M, double* B) {
  Eigen::Matrix3d moment;
  moment << M[0], M[5], M[4], M[5], M[1], M[3], M[4], M[3], M[2];
  const double trace = M[0] + M[1] + M[2];
  Eigen::Matrix3d inv = Eigen::Matrix3d::Identity();
  if (trace > 0.0) {
    Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eigen;
    eigen.computeDirect(moment, Eigen::EigenvaluesOnly);
    const double floor = kMinMomentEigenvalueRatio * trace / 3.0;
    if (eigen.eigenvalues()(0) >= floor) {
      inv = moment.inverse();
    } else {
      eigen.computeDirect(moment, Eigen::ComputeEigenvectors);
      const Eigen::Vector3d clamped = eigen.eigenvalues().cwiseMax(floor).cwiseInverse();
      inv = eigen.eigenvectors() * clamped.asDiagonal() * eigen.eigenvectors().transpose();
    }
  }
  B[0] = inv(0, 0);
  B[1] = inv(1, 1);
  B[2] = inv(2, 2);
  B[3] = 0.5 * (inv(1, 2) + inv(2, 1));
  B[4] = 0.5 * (inv(0, 2) + inv(2, 0));
  B[5] = 0.5 * (inv(0, 1) + inv(1, 0));
}

template <class Kernel, PairForm Form>
void force_loop(const ForceInput& in, const ForceOutput& out) {
  const KinematicsInput& kin = in.kinematics;
  const double* x = kin.position.data();
  const double* v = kin.velocity.data();
  const double* m = kin.mass.data();
  const double* h = kin.smoothing_length.data();
  const double* rho = kin.density.data();
  const double* c = in.sound_speed.data();
  const double* P = in.pair_stress.data();
  const std::int32_t* offsets = kin.list->offsets.data();
  const std::int32_t* nbr = kin.list->neighbours.data();
  const std::uint8_t* active = kin.pair_active.empty() ? nullptr : kin.pair_active.data();
  double* acc = out.acceleration.data();
  double* heat = out.heating_rate.data();
  double* signal = out.signal_rate.data();
  double* pair_viscosity = out.pair_viscosity.empty() ? nullptr : out.pair_viscosity.data();
  double* pair_gradient = out.pair_gradient.empty() ? nullptr : out.pair_gradient.data();
  if (pair_viscosity) std::fill(out.pair_viscosity.begin(), out.pair_viscosity.end(), 0.0);
  if (pair_gradient) std::fill(out.pair_gradient.begin(), out.pair_gradient.end(), 0.0);
  std::fill(out.acceleration.begin(), out.acceleration.end(), 0.0);
  std::fill(out.heating_rate.begin(), out.heating_rate.end(), 0.0);
  std::fill(out.signal_rate.begin(), out.signal_rate.end(), 0.0);
  const double alpha = in.viscosity.alpha, beta = in.viscosity.beta, eps = in.viscosity.eps;
  const double* limiter = in.viscosity_switch.empty() ? nullptr : in.viscosity_switch.data();
  constexpr double reach = Kernel::support;
  for (const std::int32_t row : kin.list->visit) {  // key order, ghosts too (neighbour_list.hpp)
    const std::size_t a = static_cast<std::size_t>(row);
    const double xa = x[3 * a], ya = x[3 * a + 1], za = x[3 * a + 2];
    const double vxa = v[3 * a], vya = v[3 * a + 1], vza = v[3 * a + 2];
    const double ha = h[a], ma = m[a], rhoa = rho[a], ca = c[a];
    const double* Pa = P + 9 * a;
    double fa[3] = {0, 0, 0};
    double qa = 0.0, mua = signal[a];
    for (std::int32_t k = offsets[a]; k < offsets[a + 1]; ++k) {
      const std::uint8_t sides = active ? active[k] : kPairFull;
      if (sides == kPairCut) continue;
      const std::int32_t b = nbr[k];
      const double dx = xa - x[3 * b], dy = ya - x[3 * b + 1], dz = za - x[3 * b + 2];
      const double hab = 0.5 * (ha + h[b]);
      const double r2 = dx * dx + dy * dy + dz * dz;
      if (r2 >= reach * reach * hab * hab) continue;  // listed within the skin only
      const double f = kernel_gradient_factor<Kernel>(std::sqrt(r2), hab);
      const double gx = f * dx, gy = f * dy, gz = f * dz;
      if (pair_gradient) pair_gradient[k] = f;
      const double* Pb = P + 9 * b;
      // Only the stresses of the pair's active sides act (a failed particle's on its intact neighbour).
      const double sa = sides & kPairSideA ? 1.0 : 0.0, sb = sides & kPairSideB ? 1.0 : 0.0;

      // Monaghan-Gingold viscosity (3.3.23-24) for approaching pairs. The thesis prints
      // c_ab = (c_a + c_b)^2 and drops the beta term; we use the standard mean sound speed and
      // Pi = (-alpha c_ab mu + beta mu^2) / rho_ab.
      const double wx = vxa - v[3 * b], wy = vya - v[3 * b + 1], wz = vza - v[3 * b + 2];  // v_ab
      const double vr = wx * dx + wy * dy + wz * dz;
      double pi_ab = 0.0;
      if (vr < 0.0) {
        const double mu = hab * vr / (r2 + eps * hab * hab);
        const double cab = 0.5 * (ca + c[b]);
        pi_ab = (-alpha * cab * mu + beta * mu * mu) * 2.0 / (rhoa + rho[b]);
        if (limiter) pi_ab *= 0.5 * (limiter[a] + limiter[b]);
        mua = std::max(mua, -mu);
        signal[b] = std::max(signal[b], -mu);
        if (pair_viscosity) pair_viscosity[k] = pi_ab;
      }

      // Stress pair term t (acting on a with +, on b with - for the symmetric forms, + for fluid).
      double R[9];
      double scale = 1.0;
      if constexpr (Form == PairForm::Fluid) {
        // (Failed particles leave the fluid form's pairs: this difference has no one-sided half.)
        const double ra_rb = rhoa / rho[b], rb_ra = rho[b] / rhoa;
        for (int s = 0; s < 9; ++s) R[s] = Pb[s] * rb_ra - Pa[s] * ra_rb;
      } else {
        for (int s = 0; s < 9; ++s) R[s] = sa * Pa[s] + sb * Pb[s];
        if constexpr (Form == PairForm::Corrected) scale = 1.0 / (rhoa * rho[b]);
      }
      const double tx = scale * (R[0] * gx + R[1] * gy + R[2] * gz);
      const double ty = scale * (R[3] * gx + R[4] * gy + R[5] * gz);
      const double tz = scale * (R[6] * gx + R[7] * gy + R[8] * gz);
      const double vx = -pi_ab * gx, vy = -pi_ab * gy, vz = -pi_ab * gz;  // viscous pair term, symmetric
      const double mb = m[b];
      fa[0] += mb * (tx + vx);
      fa[1] += mb * (ty + vy);
      fa[2] += mb * (tz + vz);
      constexpr double sign_b = Form == PairForm::Fluid ? 1.0 : -1.0;
      acc[3 * b] += ma * (sign_b * tx - vx);
      acc[3 * b + 1] += ma * (sign_b * ty - vy);
      acc[3 * b + 2] += ma * (sign_b * tz - vz);
      // Viscous heating: de_a/dt = 1/2 sum_b m_b Pi_ab v_ab . grad_a W_ab (and the same for b).
      const double work = 0.5 * pi_ab * (wx * gx + wy * gy + wz * gz);
      qa += mb * work;
      heat[b] += ma * work;
    }
    acc[3 * a] += fa[0];
    acc[3 * a + 1] += fa[1];
    acc[3 * a + 2] += fa[2];
    heat[a] += qa;
    signal[a] = mua;
  }
}

}  // namespace

PairForm pair_form(const deck::SphSettings& sph) {
  if (sph.formulation == deck::Formulation::Fluid) return PairForm::Fluid;
  return sph.gradient_correction ? PairForm::Corrected : PairForm::Plain;
}

double balsara_switch(const double* L, double sound_speed, double smoothing_length) {
  const double div = std::abs(L[0] + L[4] + L[8]);
  const double wx = L[7] - L[5], wy = L[2] - L[6], wz = L[3] - L[1];  // curl v, L_ij = dv_i/dx_j
  const double curl = std::sqrt(wx * wx + wy * wy + wz * wz);
  const double floor = 1e-4 * sound_speed / smoothing_length;
  return div / (div + curl + floor);
}

double kernel_support(deck::KernelKind kernel) {
  double support = 2.0;
  with_kernel(kernel, [&](auto k) { support = decltype(k)::support; });
  return support;
}

void calc_velocity_gradient_for_particles(deck::KernelKind kernel, PairForm form, const KinematicsInput& in,
                                          const KinematicsOutput& out) {
  const std::size_t n_total = in.smoothing_length.size();
  double* T = out.scratch.data();
  double* M = T + 9 * n_total;
  std::fill(out.scratch.begin(), out.scratch.begin() + 15 * n_total, 0.0);
  with_kernel(kernel, [&](auto k) {
    with_form(form, [&](auto f) { velocity_gradient_loop<decltype(k), decltype(f)::value>(in, T, M); });
  });
  for (std::size_t a = 0; a < in.n_owned; ++a) {
    double* L = &out.velocity_gradient[9 * a];
    double* B = &out.correction[6 * a];
    const double* Ta = T + 9 * a;
    if (form == PairForm::Corrected) {
      correction_from_moments(M + 6 * a, B);
      const double Bm[9] = {B[0], B[5], B[4], B[5], B[1], B[3], B[4], B[3], B[2]};
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j)
          L[3 * i + j] = Ta[3 * i] * Bm[j] + Ta[3 * i + 1] * Bm[3 + j] + Ta[3 * i + 2] * Bm[6 + j];
    } else {
      B[0] = B[1] = B[2] = 1.0;
      B[3] = B[4] = B[5] = 0.0;
      const double inv_rho = 1.0 / in.density[a];
      for (int c = 0; c < 9; ++c) L[c] = Ta[c] * inv_rho;
    }
  }
}

void calc_pair_stress(PairForm form, const double* s, double p, double rho, const double* B, double* out) {
  const double sigma[9] = {s[0] - p, s[5], s[4], s[5], s[1] - p, s[3], s[4], s[3], s[2] - p};
  if (form != PairForm::Corrected) {
    const double inv_rho2 = 1.0 / (rho * rho);
    for (int k = 0; k < 9; ++k) out[k] = sigma[k] * inv_rho2;
    return;
  }
  const double Bm[9] = {B[0], B[5], B[4], B[5], B[1], B[3], B[4], B[3], B[2]};
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j)
      out[3 * i + j] = sigma[3 * i] * Bm[j] + sigma[3 * i + 1] * Bm[3 + j] + sigma[3 * i + 2] * Bm[6 + j];
}

void calc_forces_for_particles(deck::KernelKind kernel, PairForm form, const ForceInput& in, const ForceOutput& out) {
  with_kernel(kernel, [&](auto k) {
    with_form(form, [&](auto f) { force_loop<decltype(k), decltype(f)::value>(in, out); });
  });
}

}  // namespace hvi::sph
