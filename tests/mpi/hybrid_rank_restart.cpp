// A hybrid plate hit hard enough that the ring erodes at the hole and releases tied particles
// (the hybrid issue): an SPH sphere at 1500 m/s, off-centre, onto a 30 x 30 x 6 mm hybrid plate
// (core radius 5 mm, 1 mm spacing), [fem] erosion at a plastic strain of 0.25, and a rebalance
// threshold that repartitions and migrates particles, tied ones among them. It exercises the
// particle penalty contact (sphere on core), the particle-to-segment contact (sphere on ring) and
// the ties, across the partition. 120 steps (2.8 us; the first release at step 43):
//   - the same on 1, 2 and 3 ranks: particle and node positions and velocities, matched by id, bit
//     for bit (SPH sums in key order, nodal sums in element order, tie reactions in slave order);
//   - 60 steps, a restart (on this rank count and on 1 rank), 60 more: the same bits, the ties
//     coming from the checkpoint;
//   - particles were released (31; the count goes through the checkpoint), and every tied particle
//     sits on its face (1e-12 m).
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <fstream>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 1.0
rebalance_threshold = 1.05
[output]
interval = 1e-3
[checkpoint]
keep = 5
[fem]
erosion = { plastic_strain = 0.25 }
[[material]]
name = "steel"
include = "materials/steel_plastic_kinematic.toml"
[[body]]
name = "sphere"
material = "steel"
spacing = 1e-3
distribution = "cylindrical"
shape = { kind = "sphere", radius = 4e-3, center = [3e-3, 0, 4.3e-3] }
velocity = [0, 0, -1500]
[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
shape = { kind = "hybrid_plate", size = [0.03, 0.03], thickness = 0.006, core_radius = 0.005, center = [0, 0, -0.003], bias = 1.2 }
)";

constexpr int kSteps = 120;

void expect_same(const hvi::test::GatheredState& a, const hvi::test::GatheredState& b, const std::string& what) {
  ASSERT_EQ(a.id, b.id) << what;
  ASSERT_FALSE(a.id.empty()) << what;
  const double dx = hvi::test::relative_l2(a.position, b.position), dv = hvi::test::relative_l2(a.velocity, b.velocity);
  std::printf("%s: position %.2e velocity %.2e\n", what.c_str(), dx, dv);
  EXPECT_TRUE(hvi::test::same_bits(a.position, b.position)) << what << ": positions, relative L2 " << dx;
  EXPECT_TRUE(hvi::test::same_bits(a.velocity, b.velocity)) << what << ": velocities, relative L2 " << dv;
}

std::int64_t released(const std::string& dir) {
  std::ifstream in(dir + "/run.log");
  std::string line, last;
  while (std::getline(in, line))
    if (line.find("released when the element of its face eroded") != std::string::npos) last = line;
  return last.empty() ? 0 : std::stoll(last);
}

TEST(HybridRankRestart, SameOnAnyRankCountAndThroughARestart) {
  const int size = hvi::test::comm_size();
  const std::string dir = hvi::test::scratch_dir("hybrid_rank_restart_np" + std::to_string(size));
  const std::string deck = dir + "/hybrid.toml";
  hvi::test::write_text_file(deck, kDeck);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/straight", kSteps);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", kSteps / 2);
  hvi::test::run_deck(MPI_COMM_WORLD, deck, dir + "/split", kSteps, hvi::test::checkpoint_at(dir + "/split", kSteps / 2));
  if (hvi::test::comm_rank() == 0) {
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/serial", kSteps);
    hvi::test::run_deck(MPI_COMM_SELF, deck, dir + "/other_count", kSteps,
                        hvi::test::checkpoint_at(dir + "/split", kSteps / 2));
  }
  MPI_Barrier(MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0) {
    const std::string reference = hvi::test::last_output(dir + "/serial");
    const auto particles = hvi::test::read_output(reference), nodes = hvi::test::read_mesh_output(reference);
    for (const char* run : {"straight", "split", "other_count"}) {
      const std::string file = hvi::test::last_output(dir + "/" + run);
      expect_same(hvi::test::read_output(file), particles, std::string(run) + " particles");
      expect_same(hvi::test::read_mesh_output(file), nodes, std::string(run) + " nodes");
    }
    const std::int64_t count = released(dir + "/straight");
    std::printf("%lld tied particles released\n", static_cast<long long>(count));
    EXPECT_GT(count, 0) << "the ring should have eroded at the hole";
    for (const char* run : {"serial", "split", "other_count"})
      EXPECT_EQ(released(dir + "/" + run), count) << run << ": the count goes through the checkpoint";
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

// A model that stops with tied particles on their faces, on this rank count.
TEST(HybridRankRestart, TiedParticlesStayOnTheirFaces) {
  const std::string dir = hvi::test::scratch_dir("hybrid_faces_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "hybrid.toml", kDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  for (int s = 0; s < kSteps; ++s) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  std::int64_t tied = 0;
  const double separation = hvi::test::largest_tie_separation(sim, &tied);
  if (hvi::test::comm_rank() == 0) std::printf("%lld still tied, separation %.2e m\n", static_cast<long long>(tied), separation);
  EXPECT_GT(tied, 100);
  EXPECT_LT(separation, 1e-12);
  EXPECT_GT(sim.totals().ties_released, 0);
}

}  // namespace
