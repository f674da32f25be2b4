// The rigid-body fit of impact_metrics.hpp (residual velocity and rotation rate of the largest
// fragment, thesis 8.1.5) on a spinning, translating cloud whose particles are dealt to the ranks
// in a scattered order: every rank count gives the known centre, velocity and angular velocity.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <vector>

#include "hvi/analysis/impact_metrics.hpp"
#include "test_support.hpp"

namespace hvi::analysis {
namespace {

TEST(RigidMotionParallel, SpinningCloudSplitOverRanks) {
  const int rank = test::comm_rank(), size = test::comm_size();
  const Vec3 omega{-400.0, 120.0, 75.0}, v0{-3.0, 250.0, 40.0}, centre{0.1, -0.2, 0.3};
  std::vector<double> x, v, m;
  std::vector<std::uint8_t> selected;
  int index = 0;
  for (int k = 0; k < 7; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 5; ++i, ++index) {
        if ((index * 7) % size != rank) continue;
        const double d[3] = {2e-3 * (i - 2), 2e-3 * (j - 1), 2e-3 * (k - 3)};
        for (int c = 0; c < 3; ++c) x.push_back(centre[c] + d[c]);
        v.push_back(v0[0] + omega[1] * d[2] - omega[2] * d[1]);
        v.push_back(v0[1] + omega[2] * d[0] - omega[0] * d[2]);
        v.push_back(v0[2] + omega[0] * d[1] - omega[1] * d[0]);
        m.push_back(1e-5);
        selected.push_back(1);
      }
  const RigidMotion motion = rigid_motion(x, v, m, selected, MPI_COMM_WORLD);
  EXPECT_EQ(motion.particles, 105);
  for (int c = 0; c < 3; ++c) {
    EXPECT_NEAR(motion.centre[c], centre[c], 1e-14);
    EXPECT_NEAR(motion.velocity[c], v0[c], 1e-10);
    EXPECT_NEAR(motion.angular_velocity[c], omega[c], 1e-7);
  }
  const auto range = extent_along(x, selected, {0, 0, 1}, MPI_COMM_WORLD);
  EXPECT_NEAR(range[0], centre[2] - 6e-3, 1e-15);
  EXPECT_NEAR(range[1], centre[2] + 6e-3, 1e-15);
}

}  // namespace
}  // namespace hvi::analysis
