#include "solid_of_revolution.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace hvi::geometry {

namespace {

// Volume of the frustum swept by a straight profile piece from radius ra to rb over height h.
double frustum_volume(double h, double ra, double rb) {
  return std::numbers::pi * h * (ra * ra + ra * rb + rb * rb) / 3.0;
}

double lerp_radius(const std::array<double, 2>& p, const std::array<double, 2>& q, double z) {
  return p[1] + (q[1] - p[1]) * (z - p[0]) / (q[0] - p[0]);
}
}  // namespace

SolidOfRevolution::SolidOfRevolution(const deck::Shape& shape)
    : kind_(shape.kind), frame_(shape_frame(shape)) {
  switch (kind_) {
    case deck::ShapeKind::Cylinder:
      z_end_ = shape.length;
      radius_ = shape.radius;
      inner_radius_ = shape.inner_radius;
      break;
    case deck::ShapeKind::Sphere:
      z_begin_ = -shape.radius;
      z_end_ = shape.radius;
      radius_ = shape.radius;
      break;
    case deck::ShapeKind::Revolved:
      profile_ = shape.profile;
      if (!profile_.empty()) {
        z_begin_ = profile_.front()[0];
        z_end_ = profile_.back()[0];
      }
      break;
    case deck::ShapeKind::Box:
    case deck::ShapeKind::PlateWithHole:
    case deck::ShapeKind::PerforatedPlate:
    case deck::ShapeKind::MeshFile:
    case deck::ShapeKind::ParticleFile: break;  // not solids of revolution
  }
}

double SolidOfRevolution::max_radius() const {
  if (kind_ != deck::ShapeKind::Revolved) return radius_;
  double r = 0.0;
  for (const auto& point : profile_) r = std::max(r, point[1]);
  return r;
}

double SolidOfRevolution::outer_radius(double z) const {
  if (z < z_begin_ || z > z_end_) return 0.0;
  if (kind_ == deck::ShapeKind::Cylinder) return radius_;
  if (kind_ == deck::ShapeKind::Sphere) return std::sqrt(std::max(0.0, radius_ * radius_ - z * z));
  // Revolved: the largest radius of every profile piece that covers z, so a step in the profile
  // (two points at the same z) belongs to the closed shape with its full face.
  double r = 0.0;
  for (std::size_t i = 0; i + 1 < profile_.size(); ++i) {
    const auto& p = profile_[i];
    const auto& q = profile_[i + 1];
    if (z < p[0] || z > q[0]) continue;
    r = std::max(r, q[0] > p[0] ? lerp_radius(p, q, z) : std::max(p[1], q[1]));
  }
  return r;
}

double SolidOfRevolution::volume(double a, double b) const {
  if (kind_ == deck::ShapeKind::Cylinder)
    return std::numbers::pi * (radius_ * radius_ - inner_radius_ * inner_radius_) * (b - a);
  if (kind_ == deck::ShapeKind::Sphere)
    // pi * integral of (R^2 - z^2) over [a, b], written without the cancelling difference of
    // antiderivatives so thin slices keep full relative precision.
    return std::numbers::pi * (b - a) * (radius_ * radius_ - (a * a + a * b + b * b) / 3.0);
  // Revolved: r(z) is linear on each profile piece, so each clipped piece is an exact frustum.
  double sum = 0.0;
  for (std::size_t i = 0; i + 1 < profile_.size(); ++i) {
    const auto& p = profile_[i];
    const auto& q = profile_[i + 1];
    const double lo = std::max(a, p[0]);
    const double hi = std::min(b, q[0]);
    if (hi <= lo) continue;
    sum += frustum_volume(hi - lo, lerp_radius(p, q, lo), lerp_radius(p, q, hi));
  }
  return sum;
}

bool SolidOfRevolution::contains_local(const Vec3& local) const {
  const double rho2 = local[0] * local[0] + local[1] * local[1];
  if (kind_ == deck::ShapeKind::Sphere) return rho2 + local[2] * local[2] <= radius_ * radius_;
  if (local[2] < z_begin_ || local[2] > z_end_) return false;
  const double r = outer_radius(local[2]);
  return rho2 >= inner_radius_ * inner_radius_ && rho2 <= r * r;
}

}  // namespace hvi::geometry
