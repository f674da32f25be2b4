// Results of the FE time loop do not depend on the number of ranks: a copper cylinder meshed with
// hexahedra hits a rigid base (its bottom nodes held in z) at 300 m/s with some sideways velocity,
// and a steel block (a second FE body, so global ids run across bodies) is squeezed by a moving
// boundary. 100 steps on all ranks of the test and, independently, on rank 0 alone: node positions
// and velocities matched by id are the same bit for bit. Nodal forces and masses are summed in
// element id order and contact forces in slave order on any partition (parallel/corner_sum_plan.hpp,
// FemDomain::set_contact_forces); with a scatter and a halo sum they agreed to 1e-10 only. With
// one-point elements, with B-bar, with both, with assumed-strain elements, and with penalty contact
// between two FE bodies (a cube driven into a block off-centre, with friction: reactions cross the
// partition).
// ranks: 2 3
#include <gtest/gtest.h>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 1.0
[fem]
hourglass = { kind = "stiffness", coefficient = 0.05 }
[[material]]
name = "copper"
include = "materials/copper_linear_hardening.toml"
[[material]]
name = "steel"
include = "materials/steel_linear_hardening.toml"
[[body]]
name = "bar"
material = "copper"
method = "fem"
spacing = 1e-3
shape = { kind = "cylinder", radius = 3e-3, length = 12e-3, base = [0, 0, 0], axis = [0, 0, 1] }
velocity = [20, 0, -300]
[[body]]
name = "block"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [10e-3, 0, 0], max = [16e-3, 4e-3, 4e-3] }
[[boundary]]
body = "bar"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, 1e-6] }
fix = ["z"]
[[boundary]]
body = "block"
region = { kind = "box", min = [15.9e-3, -1, -1], max = [1, 1, 1] }
fix = ["x", "y", "z"]
velocity = [-100, 0, 0]
[[boundary]]
body = "block"
region = { kind = "box", min = [-1, -1, -1], max = [10.1e-3, 1, 1] }
fix = ["x"]
)";

hvi::test::GatheredState run_steps(const hvi::deck::Model& model, MPI_Comm comm, int steps, double* energy_error) {
  hvi::driver::Simulation sim(model, comm);
  for (int s = 0; s < steps; ++s) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  *energy_error = sim.totals().energy_error;
  return hvi::test::gather_nodes(sim);
}

void expect_rank_independent(const std::string& name, const std::string& deck, int steps = 100) {
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "impact.toml", deck);
  double error_parallel = 0.0, error_serial = 0.0;
  const auto parallel = run_steps(model, MPI_COMM_WORLD, steps, &error_parallel);
  if (hvi::test::comm_rank() == 0) {
    const auto serial = run_steps(model, MPI_COMM_SELF, steps, &error_serial);
    ASSERT_EQ(parallel.id, serial.id);
    ASSERT_FALSE(parallel.id.empty());
    std::size_t differ = 0;
    for (std::size_t k = 0; k < parallel.position.size(); ++k)
      differ += parallel.position[k] != serial.position[k] || parallel.velocity[k] != serial.velocity[k];
    EXPECT_EQ(differ, 0u) << "position or velocity components that differ from 1 rank's";
    std::printf("%s: FE nodes after %d steps, %d ranks vs 1: %zu of %zu position and velocity components "
                "differ (relative L2 %.3e, %.3e); energy error %.3e (1 rank %.3e)\n",
                name.c_str(), steps, hvi::test::comm_size(), differ, parallel.position.size(),
                hvi::test::relative_l2(parallel.position, serial.position),
                hvi::test::relative_l2(parallel.velocity, serial.velocity), error_parallel, error_serial);
    // The impact happened: the nodes were slowed down.
    double vz = 0.0;
    for (std::size_t i = 0; i < parallel.id.size(); ++i) vz += parallel.velocity[3 * i + 2];
    EXPECT_GT(vz, -300.0 * static_cast<double>(parallel.id.size()));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(FemRankEquivalence, HundredStepsMatchOneRank) { expect_rank_independent("fem_rank_equivalence", kDeck); }

// The B-bar element: eight material points per element row (multi-component state columns).
TEST(FemRankEquivalence, BBarHundredStepsMatchOneRank) {
  std::string deck = kDeck;
  const std::string fem = "[fem]\n";
  deck.replace(deck.find(fem), fem.size(), fem + "element = \"bbar\"\n");
  expect_rank_independent("fem_rank_equivalence_bbar", deck);
}

// Mixed: the bar's elements B-bar ([[body]] element), the block's one-point with hourglass control,
// all in one set of 8 points per element.
TEST(FemRankEquivalence, MixedElementsHundredStepsMatchOneRank) {
  std::string deck = kDeck;
  const std::string bar = "name = \"bar\"\n";
  deck.replace(deck.find(bar), bar.size(), bar + "element = \"bbar\"\n");
  expect_rank_independent("fem_rank_equivalence_mixed", deck);
}

// The assumed-strain element on the bar (its material points resist the hourglass patterns, and the
// stiffness spring of [fem] acts on top), the block one-point.
TEST(FemRankEquivalence, AssumedStrainHundredStepsMatchOneRank) {
  std::string deck = kDeck;
  const std::string bar = "name = \"bar\"\n";
  deck.replace(deck.find(bar), bar.size(), bar + "element = \"assumed_strain\"\n");
  expect_rank_independent("fem_rank_equivalence_assumed_strain", deck);
}

// Penalty contact between FE bodies: a cube thrown off-centre onto a block, with friction. The
// reactions of its nodes on the block's faces are found on the cube's ranks and summed on the
// block's, in slave order.
constexpr const char* kContactDeck = R"(
[run]
end_time = 1.0
[fem]
hourglass = { kind = "stiffness", coefficient = 0.05 }
[[material]]
name = "steel"
include = "materials/steel_linear_hardening.toml"
[[body]]
name = "cube"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [1.5e-3, 1.2e-3, 6.05e-3], max = [5.5e-3, 5.2e-3, 10.05e-3] }
velocity = [40, 0, -300]
[[body]]
name = "block"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [8e-3, 8e-3, 6e-3] }
[[boundary]]
body = "block"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, 1e-6] }
fix = ["x", "y", "z"]
[[contact]]
bodies = ["cube", "block"]
damping = 0.1
friction = 0.2
)";

TEST(FemRankEquivalence, ContactHundredFiftyStepsMatchOneRank) {
  expect_rank_independent("fem_rank_equivalence_contact", kContactDeck, 150);
}

}  // namespace
