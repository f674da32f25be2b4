// The Recht-Ipson fit of hvi v50 (include/hvi/sweep/recht_ipson.hpp): shots exactly on a known curve
// give back its a, p and v_bl; with three shots p stays 2; noise moves the fit little.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "hvi/sweep/recht_ipson.hpp"

namespace hvi::sweep {
namespace {

TEST(RechtIpson, RecoversAKnownCurve) {
  const RechtIpson truth{0.85, 2.6, 410.0};
  std::vector<double> v = {430, 470, 520, 600, 750, 900}, r;
  for (double speed : v) r.push_back(recht_ipson_residual(truth, speed));
  const RechtIpson fit = fit_recht_ipson(v, r, 400.0);
  EXPECT_TRUE(fit.p_fitted);
  EXPECT_NEAR(fit.a, 0.85, 1e-4);
  EXPECT_NEAR(fit.p, 2.6, 2e-3);
  EXPECT_NEAR(fit.v_bl, 410.0, 0.05);
  EXPECT_LT(fit.rms, 1e-3);
}

TEST(RechtIpson, ThreeShotsFitAAndTheLimitWithPTwo) {
  const RechtIpson truth{0.93, 2.0, 205.0};
  std::vector<double> v = {206.25, 225, 300}, r;
  for (double speed : v) r.push_back(recht_ipson_residual(truth, speed));
  const RechtIpson fit = fit_recht_ipson(v, r, 187.5);
  EXPECT_FALSE(fit.p_fitted);
  EXPECT_EQ(fit.p, 2.0);
  EXPECT_NEAR(fit.a, 0.93, 1e-6);
  EXPECT_NEAR(fit.v_bl, 205.0, 1e-4);
  EXPECT_EQ(recht_ipson_residual(fit, 150.0), 0.0);  // below the limit: stopped
}

TEST(RechtIpson, NoisyShotsStayNearTheCurve) {
  const RechtIpson truth{0.8, 2.0, 300.0};
  const std::vector<double> v = {320, 350, 400, 500, 650, 800};
  const std::vector<double> noise = {+3, -2, +4, -3, +2, -4};  // m/s
  std::vector<double> r;
  for (std::size_t i = 0; i < v.size(); ++i) r.push_back(recht_ipson_residual(truth, v[i]) + noise[i]);
  const RechtIpson fit = fit_recht_ipson(v, r, 0.0);
  EXPECT_NEAR(fit.v_bl, 300.0, 15.0);
  EXPECT_NEAR(fit.a, 0.8, 0.03);
  EXPECT_LT(fit.rms, 4.0);
}

}  // namespace
}  // namespace hvi::sweep
