// Restart equivalence (issue: "2N steps equal N steps + restart + N steps, also restarting on
// another rank count, to 1e-12"; since SPH sums are added in key order, bit for bit): hvi run to step 2N, against hvi run to step N followed by a
// restart from its final checkpoint to step 2N, on all ranks and on rank 0 alone (other rank count),
// and a first half on rank 0 alone restarted on all ranks. The final field outputs are compared by
// particle id. The deck changes max_steps on restart, as [run] may. Both SPH energy updates: the
// compatible one carries nothing but the internal energy across a restart.
// ranks: 1 2
#include <gtest/gtest.h>

#include <fstream>

#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 1.0
[output]
interval = 1e-7
[checkpoint]
keep = 5
[sph]
energy = "ENERGY"
[[material]]
name = "copper"
include = "materials/copper_linear_hardening.toml"
[[body]]
name = "bar"
material = "copper"
spacing = 1e-3
shape = { kind = "cylinder", radius = 3e-3, length = 12e-3, base = [0, 0, 0], axis = [0, 0, 1] }
distribution = "cylindrical"
velocity = [0, 0, -400]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
friction = 0.1
[[boundary]]
body = "bar"
region = { kind = "box", min = [-1, -1, 11e-3], max = [1, 1, 1] }
fix = ["x", "y"]
)";

constexpr int kHalf = 40;

void expect_same(const std::string& a, const std::string& b) {
  const auto x = hvi::test::read_output(a), y = hvi::test::read_output(b);
  ASSERT_EQ(x.id, y.id);
  const double dx = hvi::test::relative_l2(x.position, y.position);
  const double dv = hvi::test::relative_l2(x.velocity, y.velocity);
  EXPECT_TRUE(hvi::test::same_bits(x.position, y.position)) << a << " vs " << b << ": positions, relative L2 " << dx;
  EXPECT_TRUE(hvi::test::same_bits(x.velocity, y.velocity)) << a << " vs " << b << ": velocities, relative L2 " << dv;
  std::printf("%s vs %s: position %.2e velocity %.2e\n", a.c_str(), b.c_str(), dx, dv);
}

class DriverRestart : public ::testing::TestWithParam<const char*> {};

TEST_P(DriverRestart, RestartedRunsMatchUninterruptedOne) {
  const int size = hvi::test::comm_size();
  const std::string energy = GetParam();
  const std::string dir = hvi::test::scratch_dir("driver_restart_" + energy + "_np" + std::to_string(size));
  const std::string deck = dir + "/bar.toml";
  std::string text = kDeck;
  text.replace(text.find("ENERGY"), 6, energy);
  hvi::test::write_text_file(deck, text);

  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/straight", 2 * kHalf);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", kHalf);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", 2 * kHalf, hvi::test::checkpoint_at(dir + "/split", kHalf));
  if (hvi::test::comm_rank() == 0) {
    // Restart on another rank count: rank 0 alone continues what all ranks started, and the other
    // way round below.
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/self_half", kHalf);
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/other_count", 2 * kHalf, hvi::test::checkpoint_at(dir + "/split", kHalf));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/self_half", 2 * kHalf, hvi::test::checkpoint_at(dir + "/self_half", kHalf));

  if (hvi::test::comm_rank() == 0) {
    const std::string reference = hvi::test::last_output(dir + "/straight");
    expect_same(hvi::test::last_output(dir + "/split"), reference);
    expect_same(hvi::test::last_output(dir + "/other_count"), reference);
    expect_same(hvi::test::last_output(dir + "/self_half"), reference);
    // The restarted run continued the history: one row per step 0..2N, none twice.
    std::ifstream history(dir + "/split/history.csv");
    std::string line;
    int rows = 0;
    std::getline(history, line);
    while (std::getline(history, line)) ++rows;
    EXPECT_EQ(rows, 2 * kHalf + 1);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

INSTANTIATE_TEST_SUITE_P(EnergyUpdates, DriverRestart, ::testing::Values("material", "compatible"));

}  // namespace
