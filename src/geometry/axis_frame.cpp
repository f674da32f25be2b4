#include "hvi/geometry/axis_frame.hpp"

#include <cmath>

namespace hvi::geometry {

namespace {
double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}

Vec3 normalised(const Vec3& v) {
  const double length = std::sqrt(dot(v, v));
  return {v[0] / length, v[1] / length, v[2] / length};
}
}  // namespace

Vec3 AxisFrame::to_world(const Vec3& local) const {
  Vec3 world;
  for (int i = 0; i < 3; ++i)
    world[i] = origin[i] + local[0] * e1[i] + local[1] * e2[i] + local[2] * axis[i];
  return world;
}

Vec3 AxisFrame::to_local(const Vec3& world) const {
  const Vec3 d{world[0] - origin[0], world[1] - origin[1], world[2] - origin[2]};
  return {dot(d, e1), dot(d, e2), dot(d, axis)};
}

AxisFrame make_axis_frame(const Vec3& origin, const Vec3& axis) {
  AxisFrame frame;
  frame.origin = origin;
  // The parser hands over unit axes; normalising again keeps hand-built shapes (tests) consistent.
  frame.axis = normalised(axis);
  int least = 0;
  for (int i = 1; i < 3; ++i)
    if (std::abs(frame.axis[i]) < std::abs(frame.axis[least])) least = i;
  Vec3 seed{0, 0, 0};
  seed[least] = 1.0;
  const double along = frame.axis[least];
  frame.e1 = normalised({seed[0] - along * frame.axis[0], seed[1] - along * frame.axis[1],
                         seed[2] - along * frame.axis[2]});
  frame.e2 = cross(frame.axis, frame.e1);
  return frame;
}

AxisFrame shape_frame(const deck::Shape& shape) {
  switch (shape.kind) {
    case deck::ShapeKind::Cylinder:
    case deck::ShapeKind::Revolved: return make_axis_frame(shape.base, shape.axis);
    case deck::ShapeKind::Sphere: return make_axis_frame(shape.center, {0, 0, 1});
    case deck::ShapeKind::PlateWithHole:
    case deck::ShapeKind::PerforatedPlate: return make_axis_frame(shape.center, shape.axis);  // axis: the normal
    case deck::ShapeKind::Box:
    case deck::ShapeKind::MeshFile:
    case deck::ShapeKind::ParticleFile: break;
  }
  return AxisFrame{};
}

}  // namespace hvi::geometry
