// Restart of an FE run: 2N steps equal N steps + restart + N steps, also restarting on another rank
// count (the mesh is redistributed from the checkpoint), to 1e-12 on the final field output's
// node positions and velocities matched by id, and bit for bit for the two FE blocks in contact
// (no SPH body); the energy history continues where it stopped.
// The deck mixes an SPH body with the FE one, so the checkpoint holds all three tables. One-point
// elements (their hourglass energy is checkpointed) and B-bar elements. Two blocks that are in
// penalty contact at the checkpoint, sliding with friction: the contact work so far, dt_c of 4.2.8
// and every slave's engaged depth and friction stick are checkpointed (without the stick the
// restarted run differs).
// ranks: 1 2
#include <gtest/gtest.h>

#include <fstream>
#include <sstream>

#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 1.0
[output]
interval = 1e-7
[checkpoint]
keep = 5
[[material]]
name = "copper"
include = "materials/copper_linear_hardening.toml"
[[body]]
name = "bar"
material = "copper"
method = "fem"
spacing = 1e-3
shape = { kind = "cylinder", radius = 3e-3, length = 10e-3, base = [0, 0, 0], axis = [0, 0, 1] }
velocity = [0, 0, -400]
[[body]]
name = "blob"
material = "copper"
spacing = 1e-3
shape = { kind = "sphere", radius = 2e-3, center = [0, 0, 20e-3] }
[[boundary]]
body = "bar"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, 1e-6] }
fix = ["z"]
)";

constexpr int kHalf = 30;

// exact: the same bits (a model of FE bodies alone, whose sums do not depend on the partition);
// else to 1e-12 (an SPH body's pair sums follow its neighbour lists).
void expect_same(const std::string& a, const std::string& b, bool exact) {
  const auto x = hvi::test::read_mesh_output(a), y = hvi::test::read_mesh_output(b);
  ASSERT_EQ(x.id, y.id);
  ASSERT_FALSE(x.id.empty());
  const double dx = hvi::test::relative_l2(x.position, y.position);
  const double dv = hvi::test::relative_l2(x.velocity, y.velocity);
  EXPECT_LT(dx, 1e-12) << a << " vs " << b;
  EXPECT_LT(dv, 1e-12) << a << " vs " << b;
  if (exact) {
    EXPECT_EQ(x.position, y.position) << a << " vs " << b;
    EXPECT_EQ(x.velocity, y.velocity) << a << " vs " << b;
  }
  std::printf("%s vs %s: node position %.2e velocity %.2e%s\n", a.c_str(), b.c_str(), dx, dv,
              exact ? " (required: the same bits)" : "");
}

// The last row of history.csv, as text.
std::string last_history_row(const std::string& dir) {
  std::ifstream in(dir + "/history.csv");
  std::string line, last;
  while (std::getline(in, line)) last = line;
  return last;
}

std::vector<double> parse_row(const std::string& row) {
  std::vector<double> values;
  std::stringstream in(row);
  std::string cell;
  while (std::getline(in, cell, ',')) values.push_back(std::stod(cell));
  return values;
}

// hourglass: the elements have hourglass control (one-point), so its energy must have grown.
// contact: the bodies are in contact at the checkpoint, so the contact energy is not zero there.
void expect_restart_equivalence(const std::string& name, const std::string& deck_text, bool hourglass,
                                bool contact = false, bool exact = false) {
  const int size = hvi::test::comm_size();
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(size));
  const std::string deck = dir + "/bar.toml";
  hvi::test::write_text_file(deck, deck_text);

  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/straight", 2 * kHalf);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", kHalf);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", 2 * kHalf, hvi::test::checkpoint_at(dir + "/split", kHalf));
  if (hvi::test::comm_rank() == 0) {
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/self_half", kHalf);
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/self_half_first", kHalf);
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/other_count", 2 * kHalf, hvi::test::checkpoint_at(dir + "/split", kHalf));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/self_half", 2 * kHalf, hvi::test::checkpoint_at(dir + "/self_half", kHalf));

  if (hvi::test::comm_rank() == 0) {
    const std::string reference = hvi::test::last_output(dir + "/straight");
    expect_same(hvi::test::last_output(dir + "/split"), reference, exact);
    expect_same(hvi::test::last_output(dir + "/other_count"), reference, exact);
    expect_same(hvi::test::last_output(dir + "/self_half"), reference, exact);
    // Energies (kinetic, internal, total, hourglass) at the end agree too: the hourglass energy is
    // carried in the checkpoint.
    const auto a = parse_row(last_history_row(dir + "/straight"));
    const auto b = parse_row(last_history_row(dir + "/other_count"));
    ASSERT_EQ(a.size(), b.size());
    for (const int column : {3, 4, 5, 6, 13})
      EXPECT_NEAR(a[column], b[column], 1e-9 * std::abs(a[column]) + 1e-300) << "history column " << column;
    if (hourglass) {
      EXPECT_GT(a[13], 0.0) << "the run should have done hourglass work";
    }
    if (contact) {
      const auto at_checkpoint = parse_row(last_history_row(dir + "/self_half_first"));
      EXPECT_GT(std::abs(at_checkpoint[5]), 0.0) << "the blocks should be in contact at the checkpoint";
    }
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

TEST(FemRestart, RestartedRunsMatchUninterruptedOne) { expect_restart_equivalence("fem_restart", kDeck, true); }

// B-bar elements: their eight material points per row go through the checkpoint too.
TEST(FemRestart, BBarRestartedRunsMatchUninterruptedOne) {
  expect_restart_equivalence("fem_restart_bbar", std::string(kDeck) + "[fem]\nelement = \"bbar\"\n", false);
}

// Assumed-strain elements with the stiffness spring on top: eight material points and the spring's
// stored forces, which must both carry over for the hourglass energy to match.
TEST(FemRestart, AssumedStrainRestartedRunsMatchUninterruptedOne) {
  const std::string fem =
      "[fem]\nelement = \"assumed_strain\"\nhourglass = { kind = \"stiffness\", coefficient = 0.02 }\n";
  expect_restart_equivalence("fem_restart_assumed_strain", std::string(kDeck) + fem, true);
}

// Two elastic blocks 0.1 mm apart at 200 m/s, sliding at 100 m/s with friction 0.3: they touch after about 0.5 us and are pressed together
// at step 30 (2.4 us), where the run is split; the collision ends within the 60 steps.
constexpr const char* kBlocks = R"(
[run]
end_time = 1.0
[output]
interval = 1e-7
[checkpoint]
keep = 5
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "striker"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-4.05e-3, 0, 0], max = [-0.05e-3, 4e-3, 4e-3] }
velocity = [200, 100, 0]
[[body]]
name = "struck"
material = "steel"
method = "fem"
spacing = 1.3333333333333333e-3
shape = { kind = "box", min = [0.05e-3, 0.3e-3, -0.2e-3], max = [4.05e-3, 4.3e-3, 3.8e-3] }
[[contact]]
bodies = ["striker", "struck"]
friction = 0.3
)";

TEST(FemRestart, RestartInContactMatchesUninterruptedRun) {
  expect_restart_equivalence("fem_restart_contact", kBlocks, true, true, true);
}

}  // namespace
