// The metric formulas of thesis 7.2 and 8.1.5 (impact_metrics.hpp) against hand-made histories and
// point sets with known answers.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <vector>

#include "hvi/analysis/impact_metrics.hpp"

namespace hvi::analysis {
namespace {

TEST(ImpactMetrics, PercentileInterpolatesBetweenOrderStatistics) {
  const std::vector<double> v{5, 1, 4, 2, 3};  // sorted 1..5: rank p/100 * 4
  EXPECT_DOUBLE_EQ(percentile(v, 0), 1.0);
  EXPECT_DOUBLE_EQ(percentile(v, 100), 5.0);
  EXPECT_DOUBLE_EQ(percentile(v, 50), 3.0);
  EXPECT_DOUBLE_EQ(percentile(v, 95), 4.8);  // rank 3.8
  EXPECT_THROW(percentile(std::vector<double>{}, 50), std::invalid_argument);
}

TEST(ImpactMetrics, SmoothedMaximumCutsAOneSampleSpike) {
  // 101 samples of a triangle pulse peaking at 100 N, plus one numerical spike of 500 N. p95 over
  // the 102 values: rank 0.95 * 101 = 95.95 of the sorted list.
  std::vector<double> f;
  for (int k = 0; k <= 100; ++k) f.push_back(100.0 * (1.0 - std::abs(k - 50) / 50.0));
  std::vector<double> spiked = f;
  spiked.push_back(500.0);
  const double p95 = percentile(spiked, 95.0);
  EXPECT_DOUBLE_EQ(smoothed_maximum(spiked), 1.05 * p95);
  EXPECT_LT(smoothed_maximum(spiked), 100.0 * 1.05);
  // Sorted, the triangle holds two of each of 0, 2, ..., 98 (index k: 2 floor(k/2)), then 100, then
  // the spike: rank 95.95 lies between index 95 (94 N) and 96 (96 N), at 95.9 N.
  EXPECT_NEAR(p95, 95.9, 1e-12);
  EXPECT_NEAR(smoothed_maximum(spiked), 100.695, 1e-9);
  // Without the spike the limit is the true maximum when 1.05 p95 passes it.
  const std::vector<double> flat(50, 10.0);
  EXPECT_DOUBLE_EQ(smoothed_maximum(flat), 10.0);
}

TEST(ImpactMetrics, ReleaseTimeIsTheSignChangeOfTheNormalVelocity) {
  // v(t) = 800 - 1e8 t (m/s): the sphere stops and turns back at t = 8 us.
  std::vector<double> t, v;
  for (int k = 0; k <= 20; ++k) {
    t.push_back(k * 0.7e-6);
    v.push_back(800.0 - 1e8 * t.back());
  }
  const auto release = release_time(t, v);
  ASSERT_TRUE(release.has_value());
  EXPECT_NEAR(*release, 8e-6, 1e-18);
  // Never turning back: no release.
  EXPECT_FALSE(release_time(t, std::vector<double>(t.size(), 10.0)).has_value());
  // Starting at rest then moving away is not a release either.
  std::vector<double> away(t.size(), -5.0);
  EXPECT_FALSE(release_time(t, away).has_value());
}

TEST(ImpactMetrics, RigidMotionOfASpinningCube) {
  // A lattice cube spinning at omega about an axis through its centre while translating.
  const Vec3 omega{30.0, -20.0, 50.0}, v0{100.0, -3.0, 7.0}, centre{1.0, 2.0, -0.5};
  std::vector<double> x, v, m;
  std::vector<std::uint8_t> selected;
  for (int k = 0; k < 4; ++k)
    for (int j = 0; j < 5; ++j)
      for (int i = 0; i < 6; ++i) {
        const double r[3] = {centre[0] + 1e-3 * (i - 2.5), centre[1] + 1e-3 * (j - 2.0), centre[2] + 1e-3 * (k - 1.5)};
        const double d[3] = {r[0] - centre[0], r[1] - centre[1], r[2] - centre[2]};
        x.insert(x.end(), r, r + 3);
        v.push_back(v0[0] + omega[1] * d[2] - omega[2] * d[1]);
        v.push_back(v0[1] + omega[2] * d[0] - omega[0] * d[2]);
        v.push_back(v0[2] + omega[0] * d[1] - omega[1] * d[0]);
        m.push_back(2e-6);
        selected.push_back(1);
      }
  // One more particle, far away and not selected, must not matter.
  x.insert(x.end(), {9.0, 9.0, 9.0});
  v.insert(v.end(), {1e4, 1e4, 1e4});
  m.push_back(1.0);
  selected.push_back(0);
  const RigidMotion motion = rigid_motion(x, v, m, selected, MPI_COMM_SELF);
  EXPECT_EQ(motion.particles, 120);
  EXPECT_NEAR(motion.mass, 120 * 2e-6, 1e-18);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(motion.centre[c], centre[c], 1e-14);
    EXPECT_NEAR(motion.velocity[c], v0[c], 1e-11);
    EXPECT_NEAR(motion.angular_velocity[c], omega[c], 1e-8);
  }
}

TEST(ImpactMetrics, ExtentAndAngle) {
  const std::vector<double> x{0, 0, 1, 0, 0, -2, 5, 5, 3};
  const std::vector<std::uint8_t> selected{1, 1, 0};
  const auto range = extent_along(x, selected, {0, 0, -1}, MPI_COMM_SELF);
  EXPECT_DOUBLE_EQ(range[0], -1.0);
  EXPECT_DOUBLE_EQ(range[1], 2.0);
  const double s3 = std::sqrt(3.0);
  EXPECT_NEAR(angle_to({50.0, 0.0, -50.0 * s3}, {0, 0, -1}), std::numbers::pi / 6, 1e-15);
  EXPECT_DOUBLE_EQ(angle_to({0, 0, 0}, {0, 0, 1}), 0.0);
}

}  // namespace
}  // namespace hvi::analysis
