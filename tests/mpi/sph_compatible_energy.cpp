// The compatible energy update ([sph] energy = "compatible", sph/pair_work.hpp) keeps kinetic plus
// internal energy (plus the contact's work) to round-off at every step: in an elastic collision of two
// steel blocks and in a detonating Comp B column, where the material update's books drift at first
// order in dt. The answer does not depend on the rank count. (The shock's state against the Hugoniot,
// for both updates: sph_plate_impact_hugoniot.cpp.)
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

// Two 6 mm elastic steel cubes of 1 mm particles meet at 2 x 20 m/s through the penalty contact
// (its work is booked at the kick's velocities, so it is exact too) and part again.
constexpr const char* kCollision = R"(
[run]
end_time = 8e-6
[sph]
energy = "ENERGY"
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "left"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-6.05e-3, 0, 0], max = [-0.05e-3, 6e-3, 6e-3] }
velocity = [20, 0, 0]
[[body]]
name = "right"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0.05e-3, 0, 0], max = [6.05e-3, 6e-3, 6e-3] }
velocity = [-20, 0, 0]
)";

// A 6 x 6 x 24 mm Comp B column lit at one end (programmed burn, JWL): the detonation's energy is
// the products' internal energy at the start, released as work.
constexpr const char* kColumn = R"(
[run]
end_time = 3e-6
[sph]
energy = "ENERGY"
gradient_correction = false
[[material]]
name = "compb"
include = "materials/comp_b_elek.toml"
[[body]]
name = "charge"
material = "compb"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [6e-3, 6e-3, 24e-3] }
[[detonation]]
body = "charge"
point = [3e-3, 3e-3, 0]
time = 0
)";

struct Books {
  double worst = 0.0;      // largest |energy error|
  double worst_step = 0.0; // largest change of the energy error in one step
  double internal = 0.0;   // internal energy at the end
  hvi::test::GatheredState state;
};

Books run(const char* text, const std::string& energy, const std::string& name, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  const std::string dir = hvi::test::scratch_dir(name + "_" + energy + "_np" + std::to_string(size), comm);
  std::string deck = text;
  deck.replace(deck.find("ENERGY"), 6, energy);
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, name + ".toml", deck, comm);
  hvi::driver::Simulation sim(model, comm);
  Books books;
  double last = 0.0;
  while (sim.clock().time < model.run.end_time * (1.0 - 1e-12)) {
    sim.compute_forces();
    sim.kick(false);
    const double error = sim.totals().energy_error;
    books.worst = std::max(books.worst, std::abs(error));
    books.worst_step = std::max(books.worst_step, std::abs(error - last));
    last = error;
    sim.drift();
  }
  books.internal = sim.totals().internal;
  books.state = hvi::test::gather_state(sim);
  return books;
}

TEST(SphCompatibleEnergy, ElasticCollisionKeepsTheBooksToRoundOff) {
  const Books material = run(kCollision, "material", "collision", MPI_COMM_WORLD);
  const Books compatible = run(kCollision, "compatible", "collision", MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0)
    std::printf("elastic collision: worst energy error %.2e (largest step %.2e) with the material update, %.2e "
                "(%.2e) compatible\n",
                material.worst, material.worst_step, compatible.worst, compatible.worst_step);
  EXPECT_GT(compatible.internal, 0.0);  // the blocks were compressed (elastic energy is internal)
  EXPECT_LT(compatible.worst_step, 1e-13);
  EXPECT_LT(compatible.worst, 1e-12);
}

TEST(SphCompatibleEnergy, DetonationKeepsTheBooksToRoundOff) {
  const Books material = run(kColumn, "material", "column", MPI_COMM_WORLD);
  const Books compatible = run(kColumn, "compatible", "column", MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0)
    std::printf("detonation column: worst energy error %.2e with the material update, %.2e compatible\n",
                material.worst, compatible.worst);
  EXPECT_LT(compatible.worst, 1e-12);
  // The products did work: kinetic energy came out of the internal energy, as much with either update
  // (their difference is the material update's first-order error, 1e-2 here).
  EXPECT_NEAR(compatible.internal / material.internal, 1.0, 0.05);
}

TEST(SphCompatibleEnergy, SameAnswerOnOneRank) {
  const Books parallel = run(kCollision, "compatible", "collision_equal", MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0) {
    // Named by the test's rank count: the np1 and np2 variants of this test may run at once.
    const Books serial =
        run(kCollision, "compatible", "collision_serial_of" + std::to_string(hvi::test::comm_size()), MPI_COMM_SELF);
    ASSERT_EQ(parallel.state.id, serial.state.id);
    EXPECT_TRUE(hvi::test::same_bits(parallel.state.position, serial.state.position));
    EXPECT_TRUE(hvi::test::same_bits(parallel.state.velocity, serial.state.velocity));
    // A sum over the ranks, added in another order.
    EXPECT_NEAR(parallel.internal, serial.internal, 1e-13 * serial.internal);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
