// Issue 4: "a bar pulled in tension: total-Lagrangian SPH stays intact where the symmetric formulation
// shows tensile instability". An elastic steel bar (30 x 6 x 6 particles) is pulled from both ends at
// 10 m/s to 10 % strain. Elastic material has no physical localisation, so particles that were
// neighbours drifting apart by more than the kernel support 2h is numerical fracture. The plain
// symmetric form (3.3.13) breaks the bar so; total-Lagrangian SPH (3.3.26-30) keeps every
// neighbour gap close to the 10 % mean stretch, and gives the same state on all ranks as on one.
// ranks: 1 2
// sanitized: no (68 s under the sanitizers against 16 s; the same formulations run sanitized in
// sph_rank_equivalence)
#include <gtest/gtest.h>

#include <cmath>
#include <regex>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 150e-6
cfl = 0.5
[sph]
formulation = "FORMULATION"
gradient_correction = CORRECTION
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "bar"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [30e-3, 6e-3, 6e-3] }
[[boundary]]
body = "bar"
region = { kind = "box", min = [-1, -1, -1], max = [2e-3, 1, 1] }
fix = ["x", "y", "z"]
velocity = [-10, 0, 0]
[[boundary]]
body = "bar"
region = { kind = "box", min = [28e-3, -1, -1], max = [1, 1, 1] }
fix = ["x", "y", "z"]
velocity = [10, 0, 0]
)";

constexpr int kAlongBar = 30;
constexpr double kSpacing = 1e-3, kSupport = 2.0 * 1.3 * kSpacing;

struct Gaps {
  double largest = 0.0;  // largest distance between particles that started as x-neighbours, in dx
  int beyond_support = 0;
};

// Particles are generated x fastest, so ids i and i + 1 in the same row started one spacing apart.
Gaps neighbour_gaps(const hvi::test::GatheredState& state) {
  Gaps gaps;
  for (std::size_t a = 0; a + 1 < state.id.size(); ++a) {
    if (state.id[a] % kAlongBar == kAlongBar - 1) continue;
    double d2 = 0.0;
    for (int c = 0; c < 3; ++c) d2 += std::pow(state.position[3 * (a + 1) + c] - state.position[3 * a + c], 2);
    const double d = std::sqrt(d2);
    gaps.largest = std::max(gaps.largest, d / kSpacing);
    gaps.beyond_support += d > kSupport;
  }
  return gaps;
}

hvi::test::GatheredState pull(const std::string& formulation, bool correction, MPI_Comm comm) {
  std::string deck = std::regex_replace(kDeck, std::regex("FORMULATION"), formulation);
  deck = std::regex_replace(deck, std::regex("CORRECTION"), correction ? "true" : "false");
  const std::string dir = hvi::test::scratch_dir("tensile_" + formulation + "_np" +
                                                 std::to_string(hvi::test::comm_size(comm)), comm);
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "bar.toml", deck, comm);
  hvi::driver::Simulation sim(model, comm);
  while (sim.clock().time < model.run.end_time) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  return hvi::test::gather_state(sim);
}

TEST(SphTensileInstability, TotalLagrangianStaysIntactWhereSymmetricBreaks) {
  const auto symmetric = pull("symmetric", false, MPI_COMM_WORLD);
  const auto total = pull("total_lagrangian", true, MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0) {
    const Gaps s = neighbour_gaps(symmetric), t = neighbour_gaps(total);
    std::printf("largest neighbour gap: symmetric %.2f dx (%d beyond 2h), total-Lagrangian %.2f dx (%d beyond 2h)\n",
                s.largest, s.beyond_support, t.largest, t.beyond_support);
    EXPECT_GT(s.beyond_support, 0) << "the plain symmetric form should show the tensile instability here";
    EXPECT_EQ(t.beyond_support, 0);
    EXPECT_LT(t.largest, 1.3) << "total-Lagrangian gaps stay near the mean stretch of 1.1";
  }
  // Total-Lagrangian SPH gives the same state on one rank as on all of them.
  if (hvi::test::comm_size() > 1 && hvi::test::comm_rank() == 0) {
    const auto serial = pull("total_lagrangian", true, MPI_COMM_SELF);
    ASSERT_EQ(serial.id, total.id);
    EXPECT_LT(hvi::test::relative_l2(total.position, serial.position), 1e-10);
    EXPECT_LT(hvi::test::relative_l2(total.velocity, serial.velocity), 1e-10);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

}  // namespace
