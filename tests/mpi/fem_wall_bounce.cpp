// An elastic FE block bouncing off a rigid wall: its nodes touch the wall through the penalty force
// of the particles (contact radius 0). Total energy (penalty energy as contact energy) stays within
// 1 %, and the block leaves the wall moving away from it with most of its kinetic energy. A fast bar
// arriving from a gap loses no more energy at the onset of contact than the spring's step allows.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 12e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "block"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-5e-3, -5e-3, 0.1e-3], max = [5e-3, 5e-3, 10.1e-3] }
velocity = [0, 0, -50]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
)";

// Runs the model to its end time; the worst energy error and the peak wall force on the way.
struct Watched {
  double worst = 0.0, peak_force = 0.0;
};
Watched run_to_end(hvi::driver::Simulation& sim, double end_time) {
  Watched w;
  while (sim.clock().time < end_time * (1.0 - 1e-12)) {
    sim.compute_forces();
    sim.kick(false);
    w.worst = std::max(w.worst, std::abs(sim.totals().energy_error));
    w.peak_force = std::max(w.peak_force, sim.totals().wall_force[0]);
    sim.drift();
  }
  return w;
}

TEST(FemWallBounce, BlockReboundsAndConservesEnergy) {
  const std::string dir = hvi::test::scratch_dir("fem_wall_bounce_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "block.toml", kDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  const auto [worst, peak_force] = run_to_end(sim, model.run.end_time);
  sim.compute_forces();
  sim.kick(true);
  const hvi::driver::Totals& t = sim.totals();
  const double ke0 = 0.5 * t.mass * 50.0 * 50.0;
  if (hvi::test::comm_rank() == 0)
    std::printf("FE block on %d ranks: worst energy error %.2e, peak wall force %.3e N, final momentum z %.4e "
                "(initial %.4e), kinetic energy %.1f %% of the initial\n",
                hvi::test::comm_size(), worst, peak_force, t.momentum[2], -50.0 * t.mass, 100 * t.kinetic / ke0);
  EXPECT_LT(worst, 0.01);
  EXPECT_GT(peak_force, 0.0);
  EXPECT_GT(t.momentum[2], 0.5 * 50.0 * t.mass);  // rebounded
  EXPECT_GT(t.kinetic, 0.5 * ke0);
  EXPECT_EQ(t.contact, 0.0);  // off the wall again
}

// A 4 x 4 x 20 mm steel bar of 1 mm elements arrives at 200 m/s from 0.1 mm above the wall. Its
// 25 face nodes start to penetrate between two steps; the energy error of a penalty wall is the
// energy of the penetration that happens before the force acts, so it grows with the step the nodes
// arrive at. The nodes about to touch set the spring's step one step ahead (walls.hpp): measured
// worst error 1.0e-3 of the kinetic energy over these 12 us; arriving at the free-flight step
// (1e-7 s instead of 3.5e-8 s) 5.4e-3. The bound 2e-3 is a regression band from those runs
// (docs/measurements.md "Energy at contact onset").
TEST(FemWallBounce, FastBarArrivingFromAGapKeepsItsEnergyAtContactOnset) {
  const std::string dir = hvi::test::scratch_dir("fem_wall_onset_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "bar.toml", R"(
[run]
end_time = 12e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "bar"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-2e-3, -2e-3, 0.1e-3], max = [2e-3, 2e-3, 20.1e-3] }
velocity = [0, 0, -200]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
)");
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  const auto [worst, peak_force] = run_to_end(sim, model.run.end_time);
  if (hvi::test::comm_rank() == 0)
    std::printf("FE bar at 200 m/s on %d ranks: worst energy error %.2e, peak wall force %.3e N\n",
                hvi::test::comm_size(), worst, peak_force);
  EXPECT_GT(peak_force, 1e5);  // it did hit: rho c v A = 7850 * 5900 * 200 * 16e-6 = 1.5e5 N
  EXPECT_LT(worst, 2e-3);
}

}  // namespace
