// The geometry of a tie with offset (contact/tied_offset.hpp, thesis 4.3), on a warped segment:
// the projection reproduces the particle's position (no projection onto the surface), also for a
// particle beyond the segment's edge; the tied position follows a rigid motion of the corners; the
// corner forces sum to the particle's force, have its moment, and do its work on any corner motion
// (checked against a central difference of the tied position); the mass weights are the clamped
// shape functions.
#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "hvi/contact/tied_offset.hpp"

namespace hvi::contact {
namespace {

// A warped unit-ish face (corner 2 lifted) whose right-hand normal points along +z.
const std::array<double, 12> kCorners = {0.0, 0.0, 0.0, 1.0, 0.1, 0.0, 1.1, 1.0, 0.3, -0.1, 0.9, 0.05};

std::array<double, 3> moment(const std::array<double, 3>& x, const double* f) {
  return {x[1] * f[2] - x[2] * f[1], x[2] * f[0] - x[0] * f[2], x[0] * f[1] - x[1] * f[0]};
}

TEST(ContactTiedOffset, ProjectionKeepsTheParticleWhereItIs) {
  for (const std::array<double, 3> p : {std::array<double, 3>{0.4, 0.5, 0.2}, {0.7, 0.2, -0.15}, {1.4, 0.5, 0.3}}) {
    const TiedPoint t = project_onto_segment(kCorners, p.data());
    ASSERT_TRUE(t.converged);
    const std::array<double, 3> x = tied_position(kCorners, t);
    for (int c = 0; c < 3; ++c) EXPECT_NEAR(x[c], p[c], 1e-14) << "component " << c;
  }
  // Beyond the edge xi = +1: the extended surface holds it, the distance is to the edge.
  const double outside[3] = {1.4, 0.5, 0.3};
  const TiedPoint t = project_onto_segment(kCorners, outside);
  EXPECT_GT(t.xi, 1.0);
  EXPECT_GT(distance_to_segment(kCorners, t, outside), std::abs(t.offset));
  const double above[3] = {0.5, 0.5, 0.4};
  const TiedPoint inside = project_onto_segment(kCorners, above);
  EXPECT_GT(inside.offset, 0.0) << "the normal points out of the right-hand order";
  EXPECT_NEAR(distance_to_segment(kCorners, inside, above), inside.offset, 1e-14);
}

TEST(ContactTiedOffset, OffsetTurnsWithTheSegment) {
  const double p[3] = {0.3, 0.6, 0.25};
  const TiedPoint t = project_onto_segment(kCorners, p);
  // Rotate the corners by 0.7 rad about (1, 2, 3)/|.| and shift them; the tied position must be the
  // rotated and shifted particle.
  const double axis[3] = {1 / std::sqrt(14.0), 2 / std::sqrt(14.0), 3 / std::sqrt(14.0)}, angle = 0.7;
  const double shift[3] = {0.5, -2.0, 1.0};
  const auto rotate = [&](const double* x) {
    const double c = std::cos(angle), s = std::sin(angle), k = (1 - c) * (axis[0] * x[0] + axis[1] * x[1] + axis[2] * x[2]);
    const double cr[3] = {axis[1] * x[2] - axis[2] * x[1], axis[2] * x[0] - axis[0] * x[2], axis[0] * x[1] - axis[1] * x[0]};
    std::array<double, 3> out;
    for (int d = 0; d < 3; ++d) out[d] = c * x[d] + s * cr[d] + k * axis[d] + shift[d];
    return out;
  };
  std::array<double, 12> moved;
  for (int i = 0; i < 4; ++i) {
    const std::array<double, 3> r = rotate(&kCorners[3 * i]);
    for (int d = 0; d < 3; ++d) moved[3 * i + d] = r[d];
  }
  const std::array<double, 3> expected = rotate(p), x = tied_position(moved, t);
  for (int d = 0; d < 3; ++d) EXPECT_NEAR(x[d], expected[d], 1e-14);
}

TEST(ContactTiedOffset, CornerForcesCarryForceMomentAndWork) {
  std::mt19937 random(7);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (const std::array<double, 3> p : {std::array<double, 3>{0.3, 0.6, 0.25}, {1.3, -0.2, -0.2}}) {
    const TiedPoint t = project_onto_segment(kCorners, p.data());
    const double f[3] = {0.3, -1.2, 0.8};
    const std::array<double, 12> fi = tied_corner_forces(kCorners, t, f);
    double sum[3] = {0, 0, 0}, m[3] = {0, 0, 0};
    for (int i = 0; i < 4; ++i) {
      const std::array<double, 3> xi{kCorners[3 * i], kCorners[3 * i + 1], kCorners[3 * i + 2]};
      const std::array<double, 3> mi = moment(xi, &fi[3 * i]);
      for (int c = 0; c < 3; ++c) {
        sum[c] += fi[3 * i + c];
        m[c] += mi[c];
      }
    }
    const std::array<double, 3> mp = moment(p, f);
    for (int c = 0; c < 3; ++c) {
      EXPECT_NEAR(sum[c], f[c], 1e-15) << "force component " << c;
      EXPECT_NEAR(m[c], mp[c], 1e-14) << "moment component " << c;
    }
    // Virtual work: f . d phi = sum f_i . dx_i for any corner motion dx.
    for (int trial = 0; trial < 5; ++trial) {
      std::array<double, 12> dx, plus = kCorners, minus = kCorners;
      const double eps = 1e-6;
      for (int k = 0; k < 12; ++k) {
        dx[k] = u(random);
        plus[k] += eps * dx[k];
        minus[k] -= eps * dx[k];
      }
      const std::array<double, 3> xp = tied_position(plus, t), xm = tied_position(minus, t);
      double work_particle = 0.0, work_corners = 0.0;
      for (int c = 0; c < 3; ++c) work_particle += f[c] * (xp[c] - xm[c]) / (2 * eps);
      for (int k = 0; k < 12; ++k) work_corners += fi[k] * dx[k];
      EXPECT_NEAR(work_corners, work_particle, 1e-8);
    }
  }
}

TEST(ContactTiedOffset, MassWeightsAreClampedShapeFunctions) {
  const double beyond[3] = {1.6, 1.5, 0.1};
  const std::array<double, 4> w = tied_mass_weights(project_onto_segment(kCorners, beyond));
  double sum = 0.0;
  for (const double x : w) {
    EXPECT_GE(x, 0.0);
    sum += x;
  }
  EXPECT_NEAR(sum, 1.0, 1e-15);
  const std::array<double, 4> centre = tied_mass_weights({0.0, 0.0, 0.2, true});
  for (const double x : centre) EXPECT_DOUBLE_EQ(x, 0.25);
}

}  // namespace
}  // namespace hvi::contact
