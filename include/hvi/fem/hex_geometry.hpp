#pragma once
// Geometry of the 8-node hexahedron (thesis 3.2.2-3.2.4) for one element, as pure functions of its
// nodal coordinates. Node numbering (natural coordinates xi, eta, zeta of node I):
//   0 (-1,-1,-1)  1 (+1,-1,-1)  2 (+1,+1,-1)  3 (-1,+1,-1)      bottom face, counter-clockwise
//   4 (-1,-1,+1)  5 (+1,-1,+1)  6 (+1,+1,+1)  7 (-1,+1,+1)      top face above it
// so that a positively oriented element has a positive volume (the LS-DYNA / Hughes order).
namespace hvi::fem {

inline constexpr double kHexXi[8] = {-1, 1, 1, -1, -1, 1, 1, -1};
inline constexpr double kHexEta[8] = {-1, -1, 1, 1, -1, -1, 1, 1};
inline constexpr double kHexZeta[8] = {-1, -1, -1, -1, 1, 1, 1, 1};

// A 3-vector at each node of one element (coordinates, velocities, forces, gradients), one array
// per axis so that the loops over the nodes vectorise.
struct HexVectors {
  double x[8], y[8], z[8];
};

// The Flanagan-Belytschko (1981) gradient operator B_iI = dV/dx_iI = integral of dN_I/dx_i over the
// element, exact for the trilinear hexahedron. It is the "mean" (uniform-strain) gradient of the
// one-point element: the velocity gradient is L_ij = (1/V) sum_I v_iI B_jI (thesis 3.2.7, 3.2.10),
// exact for any linear velocity field on any element shape, and the internal force is
// f_iI = -sum_j sigma_ij B_jI (3.2.13 with the integral done exactly for a constant stress).
void calc_volume_gradient(const HexVectors& c, HexVectors& b);

// The exact volume of the trilinear hexahedron: V is a homogeneous cubic in the coordinates, so
// Euler's theorem gives V = (1/3) sum_I x_I . dV/dx_I. Non-positive for an inverted element.
double hex_volume(const HexVectors& c, const HexVectors& b);

// Characteristic length for the time step, L_e = V / A_max with A_max the largest face area (thesis
// 3.2.3 after 3.2.17, the LS-DYNA default). The area of a (possibly warped) face is the magnitude of
// its vector area, |d1 x d2| / 2 with d1, d2 its diagonals: exact for a planar face.
double characteristic_length(const HexVectors& c, double volume);

// The cofactors of a 3x3 matrix, C_ij = d(det J)/dJ_ij, so that (J^-1)_ji = C_ij / det J; returns
// det J.
double cofactors(const double J[3][3], double C[3][3]);

// Gradients of the shape functions at one point of the parent cube: dN_I/dx_j = J^-T dN_I/dxi.
// Returns det J (the volume per unit parent volume there); the gradients are only written when
// det J > 0, i.e. when the map is orientation preserving at that point.
double shape_gradient_at(const HexVectors& c, double xi, double eta, double zeta, HexVectors& grad);

// The 2x2x2 Gauss points xi, eta, zeta = +-1/sqrt(3) (weights 1), ordered like the nodes.
inline constexpr double kGaussAbscissa = 0.57735026918962576451;

}  // namespace hvi::fem
