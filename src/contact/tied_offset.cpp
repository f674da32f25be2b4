#include "hvi/contact/tied_offset.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/contact/node_to_segment.hpp"
#include "hvi/core/vec3.hpp"

namespace hvi::contact {

namespace {

constexpr double kCornerXi[4] = {-1, 1, 1, -1};
constexpr double kCornerEta[4] = {-1, -1, 1, 1};
constexpr int kMaxNewtonIterations = 30;

struct SurfacePoint {
  double x[3], x_xi[3], x_eta[3];
};

// x(xi, eta) and its tangents.
SurfacePoint surface_at(const std::array<double, 12>& corners, double xi, double eta) {
  SurfacePoint s{};
  const std::array<double, 4> N = segment_shape_functions(xi, eta);
  for (int i = 0; i < 4; ++i) {
    const double dxi = 0.25 * kCornerXi[i] * (1.0 + kCornerEta[i] * eta);
    const double deta = 0.25 * kCornerEta[i] * (1.0 + kCornerXi[i] * xi);
    for (int c = 0; c < 3; ++c) {
      s.x[c] += N[i] * corners[3 * i + c];
      s.x_xi[c] += dxi * corners[3 * i + c];
      s.x_eta[c] += deta * corners[3 * i + c];
    }
  }
  return s;
}

void cross(const double* a, const double* b, double* out) {
  out[0] = a[1] * b[2] - a[2] * b[1];
  out[1] = a[2] * b[0] - a[0] * b[2];
  out[2] = a[0] * b[1] - a[1] * b[0];
}

}  // namespace

TiedPoint project_onto_segment(const std::array<double, 12>& corners, const double p[3]) {
  // Stationary point of |p - x(xi, eta)|^2 / 2: r = [(x - p) . x_xi, (x - p) . x_eta] = 0, with the
  // Hessian of a bilinear surface (x_xixi = x_etaeta = 0, x_xieta = sum xi_i eta_i x_i / 4).
  double x_xieta[3] = {0, 0, 0};
  for (int i = 0; i < 4; ++i)
    for (int c = 0; c < 3; ++c) x_xieta[c] += 0.25 * kCornerXi[i] * kCornerEta[i] * corners[3 * i + c];
  TiedPoint point;
  for (int iteration = 0; iteration < kMaxNewtonIterations; ++iteration) {
    const SurfacePoint s = surface_at(corners, point.xi, point.eta);
    double d[3];
    for (int c = 0; c < 3; ++c) d[c] = s.x[c] - p[c];
    const double r0 = dot3(d, s.x_xi), r1 = dot3(d, s.x_eta);
    const double h00 = dot3(s.x_xi, s.x_xi), h11 = dot3(s.x_eta, s.x_eta);
    const double h01 = dot3(s.x_xi, s.x_eta) + dot3(d, x_xieta);
    const double det = h00 * h11 - h01 * h01;
    if (!(std::abs(det) > 0.0)) break;
    const double dxi = -(h11 * r0 - h01 * r1) / det, deta = -(h00 * r1 - h01 * r0) / det;
    point.xi += dxi;
    point.eta += deta;
    if (std::abs(dxi) + std::abs(deta) < 1e-14) {
      point.converged = true;
      break;
    }
  }
  const SurfacePoint s = surface_at(corners, point.xi, point.eta);
  double a[3];
  cross(s.x_xi, s.x_eta, a);
  const double length = std::sqrt(dot3(a, a));
  double d[3];
  for (int c = 0; c < 3; ++c) d[c] = p[c] - s.x[c];
  point.offset = dot3(d, a) / length;
  return point;
}

double distance_to_segment(const std::array<double, 12>& corners, const TiedPoint& point, const double p[3]) {
  const SurfacePoint s = surface_at(corners, std::clamp(point.xi, -1.0, 1.0), std::clamp(point.eta, -1.0, 1.0));
  double d2 = 0.0;
  for (int c = 0; c < 3; ++c) d2 += (p[c] - s.x[c]) * (p[c] - s.x[c]);
  return std::sqrt(d2);
}

std::array<double, 3> tied_position(const std::array<double, 12>& corners, const TiedPoint& point) {
  const SurfacePoint s = surface_at(corners, point.xi, point.eta);
  double a[3];
  cross(s.x_xi, s.x_eta, a);
  const double scale = point.offset / std::sqrt(dot3(a, a));
  return {s.x[0] + scale * a[0], s.x[1] + scale * a[1], s.x[2] + scale * a[2]};
}

std::array<double, 12> tied_corner_forces(const std::array<double, 12>& corners, const TiedPoint& point,
                                          const double f[3]) {
  const SurfacePoint s = surface_at(corners, point.xi, point.eta);
  double a[3];
  cross(s.x_xi, s.x_eta, a);
  const double length = std::sqrt(dot3(a, a));
  double n[3];
  for (int c = 0; c < 3; ++c) n[c] = a[c] / length;
  const double fn = dot3(f, n);
  double w[3];
  for (int c = 0; c < 3; ++c) w[c] = (f[c] - fn * n[c]) / length;
  double eta_w[3], xi_w[3];
  cross(s.x_eta, w, eta_w);
  cross(s.x_xi, w, xi_w);
  const std::array<double, 4> N = segment_shape_functions(point.xi, point.eta);
  std::array<double, 12> out{};
  for (int i = 0; i < 4; ++i) {
    const double dxi = 0.25 * kCornerXi[i] * (1.0 + kCornerEta[i] * point.eta);
    const double deta = 0.25 * kCornerEta[i] * (1.0 + kCornerXi[i] * point.xi);
    for (int c = 0; c < 3; ++c) out[3 * i + c] = N[i] * f[c] + point.offset * (dxi * eta_w[c] - deta * xi_w[c]);
  }
  return out;
}

std::array<double, 4> tied_mass_weights(const TiedPoint& point) {
  return segment_shape_functions(std::clamp(point.xi, -1.0, 1.0), std::clamp(point.eta, -1.0, 1.0));
}

}  // namespace hvi::contact
