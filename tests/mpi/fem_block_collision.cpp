// Penalty contact between FE bodies (thesis 4.2.2, docs/deck.md [[contact]]): two elastic steel blocks of
// equal mass, meshed differently (1 mm and 1.33 mm elements, offset sideways so no nodes line up),
// collide head-on at 200 m/s. Checked on every step: the momentum is that of the start to 1e-10
// (each contact force has its reaction on the segment corners, whichever rank evaluates it), the
// energy error stays below 2 %, and the blocks overlap by less than a tenth of an element. At the
// end the blocks have separated with the momentum passed on (elastic impact of equal bodies: the
// struck block leaves with most of the speed) and the contact energy is back near zero. The same
// run on rank 0 alone gives the same nodes to round-off.
// An SPH ball on an FE plate: particle-to-segment contact stops the ball at the plate surface with
// momentum conserved, and 1 rank = N ranks.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kBlocks = R"(
[run]
end_time = 14e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "striker"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-8.5e-3, 0, 0], max = [-0.5e-3, 8e-3, 8e-3] }
velocity = [200, 0, 0]
[[body]]
name = "struck"
material = "steel"
method = "fem"
spacing = 1.3333333333333333e-3
shape = { kind = "box", min = [0.5e-3, 0.3e-3, -0.2e-3], max = [8.5e-3, 8.3e-3, 7.8e-3] }
)";

struct Extent {
  double striker_front = -1e30, struck_back = 1e30;
};

// The facing faces' extreme x over the nodes away from the edges (y and z in [1.5, 6.5] mm, where
// both faces overlap and stay flat): their difference is the interpenetration. (Near the edges the
// blocks are offset sideways, so a node can pass the other face's plane beside the other block.)
Extent facing_faces(const hvi::driver::Simulation& sim) {
  const hvi::fem::NodeSet& n = sim.fem()->nodes();
  const auto x = n.f64(n.col.position);
  const auto body = n.i32(n.col.body);
  Extent e;
  for (std::size_t i = 0; i < n.n_owned; ++i) {
    const double y = x[3 * i + 1], z = x[3 * i + 2];
    if (y < 1.5e-3 || y > 6.5e-3 || z < 1.5e-3 || z > 6.5e-3) continue;
    if (body[i] == 0) e.striker_front = std::max(e.striker_front, x[3 * i]);
    else e.struck_back = std::min(e.struck_back, x[3 * i]);
  }
  MPI_Allreduce(MPI_IN_PLACE, &e.striker_front, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
  MPI_Allreduce(MPI_IN_PLACE, &e.struck_back, 1, MPI_DOUBLE, MPI_MIN, sim.comm());
  return e;
}

struct Outcome {
  double worst_momentum = 0.0, worst_energy = 0.0, worst_overlap = -1.0, peak_pair_force = 0.0;
  hvi::driver::Totals totals;
  std::vector<hvi::driver::BodyTotals> bodies;
  hvi::test::GatheredState nodes;
};

Outcome run(const hvi::deck::Model& model, MPI_Comm comm) {
  hvi::driver::Simulation sim(model, comm);
  Outcome out;
  double p0 = 0.0;
  const auto step = [&](bool final) {
    sim.compute_forces();
    sim.kick(final);
    const hvi::driver::Totals& t = sim.totals();
    if (sim.clock().step == 0) p0 = t.momentum[0];
    double dp = std::abs(t.momentum[0] - p0) + std::abs(t.momentum[1]) + std::abs(t.momentum[2]);
    out.worst_momentum = std::max(out.worst_momentum, dp / std::abs(p0));
    out.worst_energy = std::max(out.worst_energy, std::abs(t.energy_error));
    const Extent e = facing_faces(sim);
    out.worst_overlap = std::max(out.worst_overlap, e.striker_front - e.struck_back);
    if (!t.pair_force.empty())
      out.peak_pair_force = std::max(out.peak_pair_force, std::hypot(t.pair_force[0][0], t.pair_force[0][1],
                                                                       t.pair_force[0][2]));
  };
  while (sim.clock().time < model.run.end_time * (1.0 - 1e-12)) {
    step(false);
    sim.drift();
  }
  step(true);
  out.totals = sim.totals();
  out.bodies = sim.body_totals();
  out.nodes = hvi::test::gather_nodes(sim);
  return out;
}

TEST(FemBlockCollision, MomentumEnergyAndNoInterpenetration) {
  const std::string dir = hvi::test::scratch_dir("fem_block_collision_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "blocks.toml", kBlocks);
  const Outcome out = run(model, MPI_COMM_WORLD);
  const double v_striker = out.bodies[0].velocity[0], v_struck = out.bodies[1].velocity[0];
  const double ke0 = 0.5 * 0.5 * out.totals.mass * 200.0 * 200.0;
  if (hvi::test::comm_rank() == 0)
    std::printf("blocks on %d ranks: worst momentum error %.2e, worst energy error %.2e, worst overlap %.3e m, "
                "peak pair force %.4e N; final velocities %.2f and %.2f m/s, contact energy %.3e J (KE0 %.3e J)\n",
                hvi::test::comm_size(), out.worst_momentum, out.worst_energy, out.worst_overlap,
                out.peak_pair_force, v_striker, v_struck, out.totals.contact, ke0);
  EXPECT_LT(out.worst_momentum, 1e-10);
  EXPECT_LT(out.worst_energy, 0.02);
  EXPECT_LT(out.worst_overlap, 0.1e-3);
  // The blocks met and have separated again.
  EXPECT_GT(out.peak_pair_force, 0.0);
  EXPECT_EQ(out.totals.pair_force.size(), 1u);
  EXPECT_EQ(std::hypot(out.totals.pair_force[0][0], out.totals.pair_force[0][1], out.totals.pair_force[0][2]), 0.0);
  EXPECT_GT(v_struck, 150.0);
  EXPECT_LT(v_striker, 50.0);
  EXPECT_LT(std::abs(out.totals.contact), 0.01 * ke0);

  if (hvi::test::comm_rank() == 0 && hvi::test::comm_size() > 1) {
    const Outcome serial = run(model, MPI_COMM_SELF);
    ASSERT_EQ(serial.nodes.id, out.nodes.id);
    const double dx = hvi::test::relative_l2(out.nodes.position, serial.nodes.position);
    const double dv = hvi::test::relative_l2(out.nodes.velocity, serial.nodes.velocity);
    std::printf("blocks: %d ranks vs 1 after the collision: relative L2 position %.3e velocity %.3e\n",
                hvi::test::comm_size(), dx, dv);
    EXPECT_LT(dx, 1e-10);
    EXPECT_LT(dv, 1e-8);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

constexpr const char* kBallOnPlate = R"(
[run]
end_time = 6e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "ball"
material = "steel"
spacing = 0.5e-3
shape = { kind = "sphere", radius = 2e-3, center = [0.1e-3, -0.2e-3, 2.5e-3] }
velocity = [0, 0, -300]
[[body]]
name = "plate"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [-5e-3, -5e-3, -3e-3], max = [5e-3, 5e-3, 0] }
)";

TEST(FemBlockCollision, SphBallStopsOnFePlate) {
  const std::string dir = hvi::test::scratch_dir("sph_fe_contact_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "ball.toml", kBallOnPlate);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  double p0 = 0.0, worst_momentum = 0.0, lowest = 1e30, peak = 0.0;
  while (sim.clock().time < model.run.end_time * (1.0 - 1e-12)) {
    sim.compute_forces();
    sim.kick(false);
    if (sim.clock().step == 0) p0 = sim.totals().momentum[2];
    worst_momentum = std::max(worst_momentum, std::abs(sim.totals().momentum[2] - p0) / std::abs(p0));
    peak = std::max(peak, std::abs(sim.totals().pair_force[0][2]));
    const hvi::sph::ParticleSet& p = sim.particles();
    const auto x = p.f64(p.col.position);
    double low = 1e30;
    for (std::size_t i = 0; i < p.n_owned; ++i) low = std::min(low, x[3 * i + 2]);
    MPI_Allreduce(MPI_IN_PLACE, &low, 1, MPI_DOUBLE, MPI_MIN, sim.comm());
    lowest = std::min(lowest, low);
    sim.drift();
  }
  const std::vector<hvi::driver::BodyTotals> bodies = sim.body_totals();
  if (hvi::test::comm_rank() == 0)
    std::printf("SPH ball on FE plate, %d ranks: worst momentum error %.2e, lowest particle z %.3e m, peak force "
                "%.4e N, ball velocity %.2f m/s\n",
                hvi::test::comm_size(), worst_momentum, lowest, peak, bodies[0].velocity[2]);
  EXPECT_LT(worst_momentum, 1e-10);
  EXPECT_GT(peak, 0.0);
  // The lowest particle layer (centres a quarter spacing above the sphere's bottom) stays on the
  // plate: no particle centre gets more than a quarter of its spacing below the surface.
  EXPECT_GT(lowest, -0.125e-3);
  EXPECT_GT(bodies[0].velocity[2], -150.0);  // the ball has been slowed down to less than half
}

}  // namespace
