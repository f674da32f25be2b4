// The assumed-strain hexahedron: one-point kinematics whose hourglass part is resisted by the material
// itself, evaluated at the 2x2x2 Gauss points (the multiple-quadrature under-integrated element of
// Liu, Hu & Belytschko, IJNME 37 (1994), and the assumed-strain stabilisation of Belytschko &
// Bindeman, CMAME 105 (1993); LS-DYNA's hourglass type 6 is the elastic form of it).
//
// Why: the one-point element resists its hourglass patterns with an elastic spring (hex_hourglass.hpp)
// that never yields. Where the steel flows plastically under a sphere, the spring stores the elastic
// energy of bending strains the steel could not hold (9 % of the internal energy in the sphere-plate
// deck) and hands it back on release. The B-bar element resists them with the material, but takes
// every Gauss point's own Jacobian and inverts there long before the element is tangled.
//
// Kinematics. Any nodal velocity splits as v_I = a + L0 x_I + sum_alpha c_alpha Gamma_alpha,I, with
// L0 the Flanagan-Belytschko mean gradient, c_alpha = g_alpha / 8 and g_alpha = sum_I v_I gamma_alpha,I
// (hex_hourglass.hpp); the trilinear interpolation then gives v(xi) = a + L0 x(xi) + sum_alpha c_alpha
// h_alpha(xi) with h = (eta zeta, zeta xi, xi eta, xi eta zeta). Its gradient at a Gauss point is taken
// with the centre Jacobian J0 = dx/dxi(0) (the expansion about the centre; exact for a parallelepiped):
//   L_g = L0 + sum_alpha c_alpha (x) J0^-T grad_xi h_alpha(xi_g).
// No Jacobian of a Gauss point enters, so the element cannot invert at one: it fails only when its
// volume does, like the one-point element. A linear field has g = 0 and every point sees L0 (patch
// test); a rigid rotation has g = 0 too.
//
// Volume: every point takes the element's dilatation through its one density m / V (the material
// update uses only dev D and W of L_g), as in the B-bar element: no volumetric locking in plastic flow.
// Stress power, with the points' weights V / 8:
//   P = V (sbar - (p + q) I) : L0 + (V / 8) sum_g s_g : (sum_alpha c_alpha (x) grad h_alpha(g)),
// so the forces are the one-point forces of the mean stress, f_I = -(sbar - (p + q) I) B_I, plus
// hourglass forces f_iI = -sum_alpha Q_i,alpha gamma_alpha,I with generalised forces
//   Q_i,alpha = (V / 64) sum_g sum_j s_g,ij (J0^-T grad_xi h_alpha(g))_j,
// which vanish for a uniform stress (grad h_alpha sums to 0 over the Gauss points). Their work is the
// points' deviatoric work, i.e. internal energy: it is not hourglass energy.
// Thermodynamic state as in the B-bar element (bbar_hex.cpp), with the equal weights 1/8: the points
// share rho, energy and pressure; deviator, plastic strain, temperature and damage stay per point.
//
// The body's hourglass control acts on top, exactly as on a one-point element (add_hourglass_control):
// a spring against the folding that the material alone lets through where it flows at strains of
// several units (a corner's Jacobian turning negative while the volume stays positive), and the only
// hourglass energy of this element. A small stiffness coefficient does (docs/deck.md [fem]).
// Thesis 3.2.4: reduced integration with stabilisation terms that "retain the original rank".
#include <algorithm>

#include "element_kernels.hpp"
#include "hvi/fem/bulk_viscosity.hpp"
#include "hvi/fem/hex_hourglass.hpp"
#include "hvi/fem/hex_kinematics.hpp"

namespace hvi::fem {

namespace {

// grad_x h_alpha at the eight Gauss points for the centre Jacobian of x: grad[g][alpha][i].
struct HourglassGradients {
  double grad[8][kHourglassModes][3];
  bool regular = true;  // det J0 > 0
};

void calc_hourglass_gradients(const HexVectors& x, HourglassGradients& H) {
  double J[3][3] = {};  // J_ij = dx_i / dxi_j at the centre
  for (int I = 0; I < 8; ++I) {
    const double d[3] = {0.125 * kHexXi[I], 0.125 * kHexEta[I], 0.125 * kHexZeta[I]};
    for (int j = 0; j < 3; ++j) {
      J[0][j] += x.x[I] * d[j];
      J[1][j] += x.y[I] * d[j];
      J[2][j] += x.z[I] * d[j];
    }
  }
  // (J^-T u)_i = sum_j C_ij u_j / det J with the cofactors C.
  double C[3][3];
  const double det = cofactors(J, C);
  H.regular = det > 0.0;
  if (!H.regular) return;
  const double inv = 1.0 / det;
  for (int g = 0; g < 8; ++g) {
    const double xi = kGaussAbscissa * kHexXi[g], eta = kGaussAbscissa * kHexEta[g],
                 zeta = kGaussAbscissa * kHexZeta[g];
    // grad_xi of eta zeta, zeta xi, xi eta, xi eta zeta (the order of kHourglassBase).
    const double d[kHourglassModes][3] = {
        {0.0, zeta, eta}, {zeta, 0.0, xi}, {eta, xi, 0.0}, {eta * zeta, zeta * xi, xi * eta}};
    for (int alpha = 0; alpha < kHourglassModes; ++alpha)
      for (int i = 0; i < 3; ++i)
        H.grad[g][alpha][i] = inv * (C[i][0] * d[alpha][0] + C[i][1] * d[alpha][1] + C[i][2] * d[alpha][2]);
  }
}

}  // namespace

ElementOutcome calc_assumed_strain_hex(const ElementStep& step, const ElementArrays& a, std::size_t e) {
  ElementOutcome out;
  HexVectors B_mid, B;
  calc_volume_gradient(step.x_mid, B_mid);
  calc_volume_gradient(step.x, B);
  const double volume_mid = hex_volume(step.x_mid, B_mid);
  const double volume = hex_volume(step.x, B);
  HourglassGradients H_mid, H;
  calc_hourglass_gradients(step.x_mid, H_mid);
  calc_hourglass_gradients(step.x, H);
  if (!(volume_mid > 0.0) || !(volume > 0.0) || !H_mid.regular || !H.regular) {
    out.inverted = true;
    return out;
  }
  double L0[9];
  calc_velocity_gradient(B_mid, step.v, 1.0 / volume_mid, L0);
  HourglassShape shape;
  calc_hourglass_shape(step.x_mid, B_mid, volume_mid, shape);
  double g[kHourglassComponents];
  calc_hourglass_rates(shape, step.v, g);

  const double density = a.mass[e] / volume;
  const double length = characteristic_length(step.x, volume);
  const double trace = L0[0] + L0[4] + L0[8];
  const deck::FemSettings& fem = step.settings;
  const double q = bulk_viscosity(fem.bulk_linear, fem.bulk_quadratic, density, a.sound_speed[e], length, trace);
  const double q_mid = 0.5 * (a.bulk_viscosity[e] + q);

  double c = 0.0, energy = 0.0, pressure = 0.0, mean_dev[6] = {};
  double Q[kHourglassComponents] = {};
  bool all_failed = true;
  for (int p = 0; p < 8; ++p) {
    double L[9];
    for (int k = 0; k < 9; ++k) L[k] = L0[k];
    for (int alpha = 0; alpha < kHourglassModes; ++alpha)
      for (int i = 0; i < 3; ++i)
        for (int j = 0; j < 3; ++j) L[3 * i + j] += 0.125 * g[4 * i + alpha] * H_mid.grad[p][alpha][j];
    const std::size_t k = 8 * e + p;
    c = std::max(c, advance_material_point(a, k, e, step, L, density, q_mid, length));
    energy += 0.125 * a.internal_energy[k];
    pressure += 0.125 * a.pressure[k];
    const double* s = a.stress_dev + 6 * k;
    for (int m = 0; m < 6; ++m) mean_dev[m] += 0.125 * s[m];
    // Voigt xx yy zz yz xz xy as a 3x3 row: S[i][j].
    const double S[3][3] = {{s[0], s[5], s[4]}, {s[5], s[1], s[3]}, {s[4], s[3], s[2]}};
    for (int alpha = 0; alpha < kHourglassModes; ++alpha)
      for (int i = 0; i < 3; ++i)
        Q[4 * i + alpha] += (volume / 64.0) * (S[i][0] * H.grad[p][alpha][0] + S[i][1] * H.grad[p][alpha][1] +
                                               S[i][2] * H.grad[p][alpha][2]);
    all_failed = all_failed && a.failed[k] != 0;
    out.plastic_strain += 0.125 * a.plastic_strain[k];
  }
  for (int p = 0; p < 8; ++p) {
    a.internal_energy[8 * e + p] = energy;
    a.pressure[8 * e + p] = pressure;
  }

  const double pq = pressure + q;
  const double sigma[6] = {mean_dev[0] - pq, mean_dev[1] - pq, mean_dev[2] - pq, mean_dev[3], mean_dev[4], mean_dev[5]};
  for (int I = 0; I < 8; ++I) out.force.x[I] = out.force.y[I] = out.force.z[I] = 0.0;
  add_stress_forces(B, sigma, 1.0, out.force);
  calc_hourglass_shape(step.x, B, volume, shape);
  add_hourglass_forces(shape, Q, out.force);
  out.hourglass_work = add_hourglass_control(step, shape, volume, density, c, last_stiffness_scale(fem, a, e), L0,
                                             a.hourglass_stress + 12 * e, out.force);

  out.failed = all_failed;
  keep_element_state(a, e, fem, volume, c, q, length, trace, out);
  return out;
}

}  // namespace hvi::fem
