#include "hvi/fem/hex_kinematics.hpp"

namespace hvi::fem {

void calc_velocity_gradient(const HexVectors& grad, const HexVectors& v, double scale, double* L) {
  double l[9] = {};
  for (int I = 0; I < 8; ++I) {
    const double g[3] = {grad.x[I], grad.y[I], grad.z[I]};
    for (int j = 0; j < 3; ++j) {
      l[j] += v.x[I] * g[j];
      l[3 + j] += v.y[I] * g[j];
      l[6 + j] += v.z[I] * g[j];
    }
  }
  for (int k = 0; k < 9; ++k) L[k] = scale * l[k];
}

void add_stress_forces(const HexVectors& grad, const double* sigma, double scale, HexVectors& f) {
  const double sxx = scale * sigma[0], syy = scale * sigma[1], szz = scale * sigma[2];
  const double syz = scale * sigma[3], sxz = scale * sigma[4], sxy = scale * sigma[5];
  for (int I = 0; I < 8; ++I) {
    const double gx = grad.x[I], gy = grad.y[I], gz = grad.z[I];
    f.x[I] -= sxx * gx + sxy * gy + sxz * gz;
    f.y[I] -= sxy * gx + syy * gy + syz * gz;
    f.z[I] -= sxz * gx + syz * gy + szz * gz;
  }
}

}  // namespace hvi::fem
