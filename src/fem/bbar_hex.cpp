// The selectively reduced (B-bar, mean dilatation) hexahedron of thesis 3.2.4: the deviatoric part
// is integrated at the 2x2x2 Gauss points, the volumetric part with the element's mean dilatation
//   tr Lbar = (1/V) integral of div v = (1/V) sum_I v_I . B_I,
// so that each Gauss point g takes Lbar_g = L_g + (tr Lbar - tr L_g) I / 3: its own deviatoric rate
// and spin, the element's dilatation and one density m / V. Incompressible (plastic) flow then costs
// one constraint per element instead of eight, which is what removes volumetric locking; full
// integration leaves no hourglass modes.
// The forces follow from the power sum_g w_g J_g sigma_g : Lbar_g:
//   f_I = -sum_g w_g J_g s_g grad N_I(g) + (p + q) B_I,
// with B_I = sum_g w_g J_g grad N_I(g) the exact volume gradient (2x2x2 Gauss integrates det J of a
// trilinear element exactly). Weights w_g are 1.
// The thermodynamic state is the element's: the eight point updates start from the same energy and
// pressure and each adds its own deviatoric work; the element then takes their mean weighted by the
// points' volumes J_g / V over the step, and every point stores it. That is exactly the element's
// power sum_g J_g s_g : D_g - p dV/dt, so the internal energy m e matches the work of the forces
// (per-point energies with mass m/8 would not, as J_g / V differs between the points of a distorted
// element). All points share rho, so the EOS p = A(rho) + B(rho) e makes the mean pressure the
// pressure of the mean energy. Deviator, plastic strain, temperature and damage stay per point.
#include <algorithm>

#include "element_kernels.hpp"
#include "hvi/fem/bulk_viscosity.hpp"
#include "hvi/fem/hex_kinematics.hpp"

namespace hvi::fem {

namespace {

struct GaussGradients {
  HexVectors grad[8];
  double det[8];
  double volume = 0.0;
  bool positive = true;  // every det J_g > 0
};

void calc_gauss_gradients(const HexVectors& x, GaussGradients& G) {
  G.volume = 0.0;
  G.positive = true;
  for (int g = 0; g < 8; ++g) {
    const double a = kGaussAbscissa;
    G.det[g] = shape_gradient_at(x, a * kHexXi[g], a * kHexEta[g], a * kHexZeta[g], G.grad[g]);
    G.positive = G.positive && G.det[g] > 0.0;
    G.volume += G.det[g];
  }
}

}  // namespace

ElementOutcome calc_bbar_hex(const ElementStep& step, const ElementArrays& a, std::size_t e) {
  ElementOutcome out;
  GaussGradients mid, now;
  calc_gauss_gradients(step.x_mid, mid);
  calc_gauss_gradients(step.x, now);
  if (!mid.positive || !now.positive) {
    out.inverted = true;
    return out;
  }
  // Each Gauss point gets its own L_g for the deviator and the spin; its dilatation is the element's,
  // through the one density m / V (update_material_point takes the density apart from L and uses
  // only dev D and W of L). tr Lbar is left for the bulk viscosity and the time step.
  double L[8][9];
  double mean_trace = 0.0;
  for (int g = 0; g < 8; ++g) {
    calc_velocity_gradient(mid.grad[g], step.v, 1.0, L[g]);
    mean_trace += mid.det[g] * (L[g][0] + L[g][4] + L[g][8]);
  }
  mean_trace /= mid.volume;

  const double volume = now.volume;
  const double density = a.mass[e] / volume;
  const double length = characteristic_length(step.x, volume);
  const deck::FemSettings& fem = step.settings;
  const double q = bulk_viscosity(fem.bulk_linear, fem.bulk_quadratic, density, a.sound_speed[e], length, mean_trace);

  HexVectors B{};
  for (int I = 0; I < 8; ++I) out.force.x[I] = out.force.y[I] = out.force.z[I] = 0.0;
  const double q_mid = 0.5 * (a.bulk_viscosity[e] + q);
  double c = 0.0, energy = 0.0, pressure = 0.0;
  bool all_failed = true;
  for (int g = 0; g < 8; ++g) {
    const std::size_t k = 8 * e + g;
    c = std::max(c, advance_material_point(a, k, e, step, L[g], density, q_mid, length));
    const double weight = mid.det[g] / mid.volume;
    energy += weight * a.internal_energy[k];
    pressure += weight * a.pressure[k];
    add_stress_forces(now.grad[g], a.stress_dev + 6 * k, now.det[g], out.force);  // the deviator only
    for (int I = 0; I < 8; ++I) {
      B.x[I] += now.det[g] * now.grad[g].x[I];
      B.y[I] += now.det[g] * now.grad[g].y[I];
      B.z[I] += now.det[g] * now.grad[g].z[I];
    }
    all_failed = all_failed && a.failed[k] != 0;
    out.plastic_strain += a.plastic_strain[k] / 8.0;
  }
  for (int g = 0; g < 8; ++g) {
    a.internal_energy[8 * e + g] = energy;
    a.pressure[8 * e + g] = pressure;
  }
  const double p = pressure + q;
  const double isotropic[6] = {-p, -p, -p, 0.0, 0.0, 0.0};
  add_stress_forces(B, isotropic, 1.0, out.force);

  out.failed = all_failed;
  keep_element_state(a, e, fem, volume, c, q, length, mean_trace, out);
  return out;
}

}  // namespace hvi::fem
