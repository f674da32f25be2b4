#pragma once
// Velocity gradient and stress forces of one hexahedron from a gradient operator: the
// Flanagan-Belytschko B of the one-point element (scale 1/V) or the shape-function gradients at a
// Gauss point (scale 1). Both are the discrete forms of 3.2.10 and 3.2.13.
#include "hvi/fem/hex_geometry.hpp"

namespace hvi::fem {

// L_ij = scale * sum_I v_iI grad_jI, row-major (L_ij = dv_i/dx_j as material_point.hpp wants it).
void calc_velocity_gradient(const HexVectors& grad, const HexVectors& v, double scale, double* L);

// f_iI -= scale * sum_j sigma_ij grad_jI for a symmetric stress in Voigt order xx yy zz yz xz xy:
// the internal force of 3.2.13 acting on the nodes. With grad = B and scale = 1 these forces sum
// to zero (sum_I B_I = 0) and their power is -V sigma : L.
void add_stress_forces(const HexVectors& grad, const double* sigma, double scale, HexVectors& f);

}  // namespace hvi::fem
