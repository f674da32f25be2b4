// An SPH steel sphere at 1500 m/s (the top of the thesis's Application II range) never passes
// through an FE steel plate (the hybrid issue): at every step of the first 15 us no particle of the
// sphere is below the plate's rear face (its lowest node), the sphere has been stopped by the
// particle-to-segment contact (its mean velocity fell below a third of the impact speed), and the
// contact force peaked above the force the plate's flow stress needs to stop the sphere's cross
// section (sigma_y pi R^2 = 79 kN).
// ranks: 1 2
// sanitized: no (201 s under the sanitizers against 28 s; the particle-to-segment contact runs
// sanitized in body_energies and hybrid_rank_restart)
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 15e-6
[[material]]
name = "steel"
include = "materials/steel_plastic_kinematic.toml"
[[body]]
name = "sphere"
material = "steel"
spacing = 1e-3
distribution = "cylindrical"
shape = { kind = "sphere", radius = 5e-3, center = [0, 0, 5.6e-3] }
velocity = [0, 0, -1500]
[[body]]
name = "plate"
material = "steel"
method = "fem"
spacing = 1e-3
element = "assumed_strain"
hourglass = { kind = "stiffness", coefficient = 0.02 }
shape = { kind = "box", min = [-20e-3, -20e-3, -12e-3], max = [20e-3, 20e-3, 0] }
)";

TEST(SphFeNoPassThrough, SphereAt1500MetresPerSecondStaysOnItsSide) {
  const std::string dir = hvi::test::scratch_dir("no_passthrough_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "impact.toml", kDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  double worst = -HUGE_VAL, peak = 0.0;  // worst: largest (rear face - particle z), > 0 = through
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    peak = std::max(peak, std::abs(sim.totals().pair_force[0][2]));
    const hvi::sph::ParticleSet& p = sim.particles();
    const auto x = p.f64(p.col.position);
    const hvi::fem::NodeSet& nodes = sim.fem()->nodes();
    const auto nx = nodes.f64(nodes.col.position);
    double local[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    for (std::size_t i = 0; i < p.n_owned; ++i) local[0] = std::min(local[0], x[3 * i + 2]);
    for (std::size_t i = 0; i < nodes.n_owned; ++i) local[1] = std::min(local[1], nx[3 * i + 2]);
    MPI_Allreduce(MPI_IN_PLACE, local, 2, MPI_DOUBLE, MPI_MIN, MPI_COMM_WORLD);
    worst = std::max(worst, local[1] - local[0]);
    if (last) break;
    sim.drift();
  }
  const double v = sim.body_totals()[0].velocity[2];
  if (hvi::test::comm_rank() == 0)
    std::printf("deepest particle %.2f mm above the rear face at worst, sphere velocity %.1f m/s, peak force %.0f kN\n",
                -worst * 1e3, v, peak * 1e-3);
  EXPECT_LT(worst, 0.0) << "a particle went through the plate";
  EXPECT_GT(v, -500.0) << "the sphere was not stopped";
  EXPECT_GT(peak, 1e9 * M_PI * 25e-6);
}

}  // namespace
