#pragma once
// The geometry of a tie with offset (thesis 4.3): a particle p tied to a bilinear segment (an exposed
// hex face with corners x_0..x_3) keeps the local coordinates (xi, eta) of its closest point on the
// segment's surface and its signed distance g along the unit normal there, as they were at t = 0:
//   x_p = phi(x_0..x_3) = x(xi, eta) + g n(xi, eta),   x(xi, eta) = sum_i N_i(xi, eta) x_i,
//   n = a / |a|,  a = x_xi x x_eta,
// so the particle is never moved onto the surface, and its offset turns with the segment. (xi, eta)
// may lie outside [-1, 1]^2 for a particle beyond the segment's edge: the surface is extended, and
// phi still reproduces the particle's position at t = 0.
//
// The particle's force f goes to the corners as the transpose of the constraint's Jacobian,
//   f_i = (d phi / d x_i)^T f = N_i f + g (N_i,xi (x_eta x w) - N_i,eta (x_xi x w)),
//   w = (I - n n^T) f / |a|,
// which does the same work on any corner motion as f does on the particle's (virtual work), sums to
// f (momentum) and has the moment x_p x f about any point (angular momentum): phi commutes with
// rigid motions. Its mass goes to the corners with the shape functions at (xi, eta) clamped to
// [-1, 1]^2, weights that are never negative and sum to 1. Pure functions, no MPI.
#include <array>

namespace hvi::contact {

struct TiedPoint {
  double xi = 0.0, eta = 0.0;  // local coordinates of the closest point on the (extended) surface
  double offset = 0.0;         // g: signed distance along the outward normal
  bool converged = false;      // the projection found a stationary point
};

// The closest point on the segment's extended bilinear surface to p (Newton on the two tangency
// conditions, from the centre). corners: x_0..x_3 as 12 values.
TiedPoint project_onto_segment(const std::array<double, 12>& corners, const double p[3]);

// The distance from p to the segment itself ((xi, eta) clamped to [-1, 1]^2): which segment is the
// nearest, and whether p is within a tie's tolerance.
double distance_to_segment(const std::array<double, 12>& corners, const TiedPoint& point, const double p[3]);

// phi: the tied particle's position for the corners' positions.
std::array<double, 3> tied_position(const std::array<double, 12>& corners, const TiedPoint& point);

// f_i for the particle's force f, as 12 values (corner i at 3 i).
std::array<double, 12> tied_corner_forces(const std::array<double, 12>& corners, const TiedPoint& point,
                                          const double f[3]);

// The corners' shares of the particle's mass: N_i at the clamped (xi, eta).
std::array<double, 4> tied_mass_weights(const TiedPoint& point);

}  // namespace hvi::contact
