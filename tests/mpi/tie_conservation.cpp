// A hybrid block, an SPH steel cube tied on its bottom to the top face of an FE steel cube
// (20 x 20 x 10 mm each, 1 mm spacing): what the tie must conserve (the hybrid issue, thesis 4.3).
//   Momentum: the SPH half thrown sideways at 50 m/s against the FE half at rest; the tie jerks
//   them together. The total momentum (the tied particles counted through their nodes) stays
//   within 1e-12 of m v.
//   Angular momentum: the block spinning freely about (0.3, 0.2, 1)/|.| at 2000 rad/s through its
//   centre of mass; L about the origin stays within 1e-8 of |L| over 20 us (the tie's forces have
//   the moment of the particle's force, contact/tied_offset.hpp).
// In both, every tied particle sits where its tie puts it on its face's current corners (to 1e-12
// m) at the end, on any rank count.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

const std::string kBlock = R"(
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "top"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-10e-3, -10e-3, 0], max = [10e-3, 10e-3, 10e-3] }
[[body]]
name = "base"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-10e-3, -10e-3, -10e-3], max = [10e-3, 10e-3, 0] }
[[contact]]
bodies = ["top", "base"]
kind = "tied"
)";

struct Outcome {
  double worst_momentum = 0.0, worst_angular = 0.0, separation = 0.0;
  std::int64_t tied = 0;
};

Outcome run(const std::string& name, const std::string& deck, double end_time) {
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(
      dir, "block.toml", "[run]\nend_time = " + std::to_string(end_time) + "\n" + kBlock + deck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  Outcome out;
  std::array<double, 3> p0{}, L0{};
  double p_scale = 0.0, L_scale = 0.0;
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    const hvi::driver::Totals& t = sim.totals();
    if (sim.clock().step == 0) {
      p0 = t.momentum;
      L0 = t.angular_momentum;
      p_scale = 0.5 * t.mass * 50.0;
      L_scale = std::hypot(L0[0], L0[1], L0[2]);
    }
    out.worst_momentum = std::max(out.worst_momentum, std::hypot(t.momentum[0] - p0[0], t.momentum[1] - p0[1],
                                                                 t.momentum[2] - p0[2]) / p_scale);
    if (L_scale > 0.0)
      out.worst_angular = std::max(out.worst_angular,
                                   std::hypot(t.angular_momentum[0] - L0[0], t.angular_momentum[1] - L0[1],
                                              t.angular_momentum[2] - L0[2]) / L_scale);
    if (last) break;
    sim.drift();
  }
  out.separation = hvi::test::largest_tie_separation(sim, &out.tied);
  return out;
}

TEST(TieConservation, MomentumThroughTheTie) {
  const Outcome r = run("tie_momentum", "[[initial]]\nbody = \"top\"\nvelocity = [50, 0, 0]\n", 10e-6);
  if (hvi::test::comm_rank() == 0)
    std::printf("momentum: %lld tied, change at most %.2e of m v, separation %.2e m\n",
                static_cast<long long>(r.tied), r.worst_momentum, r.separation);
  EXPECT_EQ(r.tied, 400) << "the bottom layer of 20 x 20 particles";
  EXPECT_LT(r.worst_momentum, 1e-12);
  EXPECT_LT(r.separation, 1e-12);
}

TEST(TieConservation, AngularMomentumOfAFreeSpinningHybridBlock) {
  const std::string spin = "angular_velocity = [" + std::to_string(2000 * 0.3 / std::sqrt(1.13)) + ", " +
                           std::to_string(2000 * 0.2 / std::sqrt(1.13)) + ", " +
                           std::to_string(2000 / std::sqrt(1.13)) + "]\n";
  const Outcome r = run("tie_spin",
                    "[[initial]]\nbody = \"top\"\n" + spin + "[[initial]]\nbody = \"base\"\n" + spin, 20e-6);
  if (hvi::test::comm_rank() == 0)
    std::printf("spin: %lld tied, angular momentum change at most %.2e of |L|, separation %.2e m\n",
                static_cast<long long>(r.tied), r.worst_angular, r.separation);
  EXPECT_LT(r.worst_angular, 1e-8);
  EXPECT_LT(r.separation, 1e-12);
}

}  // namespace
