// The lines run.log ends with (driver/closing_report.hpp): erosion by reason, and the hourglass
// energy as a share of the internal energy, per FE body with hourglass control, with a warning above
// 10 %.
#include <gtest/gtest.h>

#include "hvi/driver/closing_report.hpp"

namespace {

using hvi::driver::closing_report;

hvi::deck::Body body(const char* name, hvi::deck::Method method) {
  hvi::deck::Body b;
  b.name = name;
  b.method = method;
  return b;
}

// A sphere and a plate of one-point elements and an SPH body, with the sphere-plate deck's shares.
struct Case {
  hvi::deck::Model model;
  hvi::driver::Totals totals;
  Case() {
    model.bodies = {body("sphere", hvi::deck::Method::Fem), body("plate", hvi::deck::Method::Fem),
                    body("debris", hvi::deck::Method::Sph)};
    totals.body_internal = {4741.4, 4488.7, 100.0};
    totals.body_hourglass = {306.2, 531.9, 0.0};
    totals.internal = 9330.1;
    totals.hourglass = 838.1;
  }
};

TEST(ClosingReport, GivesTheHourglassShareOfEachOnePointBodyAndWarnsAboveTenPercent) {
  const Case c;
  const std::vector<std::string> lines = closing_report(c.model, c.totals);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "hourglass energy 838.1 J, 9.0 % of the internal energy (sphere 6.5 %, plate 11.8 %)");
  EXPECT_EQ(lines[1].rfind("warning: the hourglass energy of body plate is 11.8 % of its internal energy, above the "
                           "10.0 %", 0),
            0u)
      << lines[1];
}

TEST(ClosingReport, LeavesOutBBarBodiesAndSaysNothingWithoutOnePointElements) {
  Case c;
  c.model.bodies[1].element = hvi::deck::ElementKind::BBar;  // the plate: no hourglass control
  std::vector<std::string> lines = closing_report(c.model, c.totals);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "hourglass energy 838.1 J, 9.0 % of the internal energy (sphere 6.5 %)");
  c.model.bodies[0].element = hvi::deck::ElementKind::BBar;
  EXPECT_TRUE(closing_report(c.model, c.totals).empty());
}

// Assumed-strain elements report the work of their spring, and nothing without one.
TEST(ClosingReport, CountsAssumedStrainBodiesWithTheirSpringOnly) {
  Case c;
  for (hvi::deck::Body& b : c.model.bodies) b.element = hvi::deck::ElementKind::AssumedStrain;
  c.model.bodies[1].hourglass_coefficient = 0.0;  // the plate: no spring
  c.totals.body_hourglass[1] = 0.0;
  c.totals.hourglass = 306.2;
  std::vector<std::string> lines = closing_report(c.model, c.totals);
  ASSERT_EQ(lines.size(), 1u);
  EXPECT_EQ(lines[0], "hourglass energy 306.2 J, 3.3 % of the internal energy (sphere 6.5 %)");
  c.model.bodies[0].hourglass_coefficient = 0.0;
  EXPECT_TRUE(closing_report(c.model, c.totals).empty());
}

TEST(ClosingReport, CountsErosionByReasonFirst) {
  Case c;
  c.totals.eroded_elements.total = 12;
  c.totals.eroded_elements.by_reason = {2, 10, 0, 1};
  const std::vector<std::string> lines = closing_report(c.model, c.totals);
  ASSERT_EQ(lines.size(), 3u);
  EXPECT_EQ(lines[0], "eroded 12 elements: inverted 2, failed 10, time step 1");
}

TEST(ClosingReport, GivesTheEnergyAloneOfABodyWithNoInternalEnergy) {
  Case c;
  c.totals.body_internal[0] = 0.0;  // e.g. every element of the sphere eroded
  const std::vector<std::string> lines = closing_report(c.model, c.totals);
  ASSERT_EQ(lines.size(), 2u);
  EXPECT_EQ(lines[0], "hourglass energy 838.1 J, 9.0 % of the internal energy (sphere 306.2 J, plate 11.8 %)");
}

}  // namespace
