// SPH results do not depend on the number of ranks, bit for bit: pair sums are added in key order
// on any partition (sph/neighbour_list.hpp). A copper sphere hits a steel plate with a wall behind
// it, in several configurations that between them use every SPH pair loop: the two bodies in one
// SPH sum (gradient-corrected symmetric form, wall with friction); in SPH-SPH penalty contact, with
// Johnson-Cook damage that fails particles, the visibility criterion and the compatible energy
// update; the fluid form; the total-Lagrangian form. Each runs 100 steps on all ranks of the test
// and, independently, on rank 0 alone; positions, velocities, densities, internal energies and
// pressures matched by id must have
// the same bits. The low rebalance threshold makes the runs repartition and migrate particles
// while they go. With pair sums in row order they agreed only to about 1e-15.
// ranks: 2 3
#include <gtest/gtest.h>

#include <string>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

struct Case {
  const char* name;
  const char* sph;       // the [sph] table's keys
  const char* extra;     // more tables ([[contact]])
  const char* ball;      // the ball's material include
  double speed;          // m/s
};

const Case kCases[] = {
    {"one_sum", "h_factor = 1.3", "", "materials/copper_linear_hardening.toml", 800.0},
    {"contact_failure", "h_factor = 1.3\nenergy = \"compatible\"\nfailure_visibility = true",
     "[[contact]]\nbodies = [\"ball\", \"plate\"]\nfriction = 0.1\n", "materials/steel_4340_jc.toml", 1500.0},
    {"fluid", "formulation = \"fluid\"", "", "materials/copper_linear_hardening.toml", 800.0},
    {"total_lagrangian", "formulation = \"total_lagrangian\"", "[[contact]]\nbodies = [\"ball\", \"plate\"]\n",
     "materials/copper_linear_hardening.toml", 800.0},
};

std::string deck_text(const Case& c) {
  return std::string("[run]\nend_time = 1.0\nrebalance_threshold = 1.02\n[sph]\n") + c.sph + R"(
[[material]]
name = "ball_material"
include = ")" + c.ball + R"("
[[material]]
name = "steel"
include = "materials/steel_linear_hardening.toml"
[[body]]
name = "ball"
material = "ball_material"
spacing = 1e-3
shape = { kind = "sphere", radius = 5e-3, center = [0, 0, 6.2e-3] }
velocity = [0, 0, -)" + std::to_string(c.speed) + R"(]
[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
shape = { kind = "cylinder", radius = 12e-3, length = 4e-3, base = [0, 0, -4e-3], axis = [0, 0, 1] }
distribution = "cylindrical"
[[wall]]
point = [0, 0, -4e-3]
normal = [0, 0, 1]
friction = 0.2
)" + c.extra;
}

struct Outcome {
  hvi::test::GatheredState state;
  std::vector<double> scalars;  // density, internal energy, pressure [3 N], by id as state
  std::int64_t rebuilds = 0, failed = 0;
};

Outcome run_steps(const hvi::deck::Model& model, MPI_Comm comm, int steps) {
  hvi::driver::Simulation sim(model, comm);
  for (int s = 0; s < steps; ++s) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  Outcome out;
  out.rebuilds = sim.neighbour_rebuilds();
  out.state = hvi::test::gather_state(sim);
  // Density, internal energy and pressure per particle, gathered by id as the positions are.
  const hvi::sph::ParticleSet& p = sim.particles();
  const auto rho = p.f64(p.col.density), e = p.f64(p.col.internal_energy), pressure = p.f64(p.col.pressure);
  const auto failed = p.u8(p.col.failed);
  std::vector<double> scalars(3 * p.n_owned);
  std::int64_t failed_here = 0;
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    scalars[3 * i] = rho[i];
    scalars[3 * i + 1] = e[i];
    scalars[3 * i + 2] = pressure[i];
    failed_here += failed[i] != 0;
  }
  MPI_Allreduce(&failed_here, &out.failed, 1, MPI_INT64_T, MPI_SUM, comm);
  out.scalars = hvi::test::gather_rows(comm, p.n_owned, p.id(), scalars, scalars).position;
  return out;
}

class SphRankEquivalence : public ::testing::TestWithParam<Case> {};

TEST_P(SphRankEquivalence, HundredStepsHaveTheSameBitsAsOneRank) {
  const Case& c = GetParam();
  const std::string dir =
      hvi::test::scratch_dir(std::string("rank_equivalence_") + c.name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "impact.toml", deck_text(c));
  const Outcome parallel = run_steps(model, MPI_COMM_WORLD, 100);
  if (hvi::test::comm_rank() == 0) {
    const Outcome serial = run_steps(model, MPI_COMM_SELF, 100);
    ASSERT_EQ(parallel.state.id, serial.state.id);
    EXPECT_GT(parallel.rebuilds, 2) << "the test should exercise neighbour-list rebuilds and migration";
    EXPECT_TRUE(hvi::test::same_bits(parallel.state.position, serial.state.position))
        << "positions, relative L2 " << hvi::test::relative_l2(parallel.state.position, serial.state.position);
    EXPECT_TRUE(hvi::test::same_bits(parallel.state.velocity, serial.state.velocity))
        << "velocities, relative L2 " << hvi::test::relative_l2(parallel.state.velocity, serial.state.velocity);
    EXPECT_TRUE(hvi::test::same_bits(parallel.scalars, serial.scalars))
        << "density, energy, pressure, relative L2 " << hvi::test::relative_l2(parallel.scalars, serial.scalars);
    EXPECT_EQ(parallel.failed, serial.failed);
    std::printf("%s: 100 steps on %d ranks and on 1, %lld rebuilds, %lld failed particles: %s\n", c.name,
                hvi::test::comm_size(), static_cast<long long>(parallel.rebuilds),
                static_cast<long long>(parallel.failed),
                hvi::test::same_bits(parallel.state.position, serial.state.position) ? "the same bits" : "DIFFERENT");
    if (std::string(c.name) == "contact_failure") {
      EXPECT_GT(parallel.failed, 0) << "particles should have failed";
    }
    // The impact really happened: the ball's momentum changed.
    double pz = 0.0;
    for (std::size_t i = 0; i < parallel.state.id.size(); ++i) pz += parallel.state.velocity[3 * i + 2];
    EXPECT_GT(pz, -c.speed * static_cast<double>(parallel.state.id.size()));
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

INSTANTIATE_TEST_SUITE_P(Configurations, SphRankEquivalence, ::testing::ValuesIn(kCases),
                         [](const ::testing::TestParamInfo<Case>& info) { return std::string(info.param.name); });

}  // namespace
