// The point sizes that reach the regularised failure strain in a run (docs/deck.md [damage]): an SPH
// cylinder and an FE box of the same steel hit a wall at 300 m/s and flow plastically at the face.
// The Johnson-Cook failure strain is a constant 1 (D1 = 1, D2 = 0), fitted at h_ref = 1 mm and
// localising at 0.1; both bodies have a 0.5 mm spacing, so every point's failure strain is
// 0.1 + 0.9 * 1 / 0.5 = 1.9 and its damage is exactly eps_p / 1.9, the particles' through their
// spacing and the elements' through V0^(1/3) of their cubes. A size that did not reach the damage
// would leave D = eps_p.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 3e-6
[[material]]
name = "steel"
density = 7800
elastic = { youngs_modulus = 210e9, poisson_ratio = 0.33 }
eos = { kind = "linear" }
strength = { kind = "linear_hardening", yield_stress = 1e9 }
damage = { kind = "johnson_cook", D1 = 1, D2 = 0, D3 = 0, regularisation_length = 1e-3, localisation_strain = 0.1 }
[[body]]
name = "sph"
material = "steel"
method = "sph"
spacing = 0.5e-3
shape = { kind = "cylinder", radius = 3e-3, length = 6e-3, base = [-8e-3, 0, 0.3e-3], axis = [0, 0, 1] }
velocity = [0, 0, -300]
[[body]]
name = "fe"
material = "steel"
method = "fem"
spacing = 0.5e-3
shape = { kind = "box", min = [5e-3, -3e-3, 0.1e-3], max = [11e-3, 3e-3, 6.1e-3] }
velocity = [0, 0, -300]
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
)";

constexpr double kRegularisedFailureStrain = 0.1 + 0.9 * 1e-3 / 0.5e-3;

// Over the rows [0, n): the largest |D - eps_p / 1.9| and how many rows flowed plastically.
struct Check {
  double worst = 0.0;
  long flowed = 0;
};
Check check_rows(std::span<const double> damage, std::span<const double> plastic_strain, std::size_t n) {
  Check c;
  for (std::size_t i = 0; i < n; ++i) {
    c.worst = std::max(c.worst, std::abs(damage[i] - plastic_strain[i] / kRegularisedFailureStrain));
    if (plastic_strain[i] > 0.01) ++c.flowed;
  }
  return c;
}

TEST(DamageRegularisation, ParticlesAndElementsFailAtTheirSizesStrain) {
  const std::string dir = hvi::test::scratch_dir("damage_regularisation_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "impact.toml", kDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  while (sim.clock().time < model.run.end_time * (1.0 - 1e-12)) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  const hvi::sph::ParticleSet& p = sim.particles();
  const Check particles = check_rows(p.f64(p.col.damage), p.f64(p.col.plastic_strain), p.n_owned);
  const hvi::fem::ElementSet& el = sim.fem()->elements();
  const Check elements = check_rows(el.f64(el.col.damage), el.f64(el.col.plastic_strain), el.n_owned);
  double worst[2] = {particles.worst, elements.worst};
  long flowed[2] = {particles.flowed, elements.flowed};
  MPI_Allreduce(MPI_IN_PLACE, worst, 2, MPI_DOUBLE, MPI_MAX, MPI_COMM_WORLD);
  MPI_Allreduce(MPI_IN_PLACE, flowed, 2, MPI_LONG, MPI_SUM, MPI_COMM_WORLD);
  if (hvi::test::comm_rank() == 0)
    std::printf("regularised damage on %d ranks: %ld particles and %ld elements past eps_p 0.01, worst |D - "
                "eps_p / 1.9| %.2e and %.2e\n",
                hvi::test::comm_size(), flowed[0], flowed[1], worst[0], worst[1]);
  EXPECT_GT(flowed[0], 20);
  EXPECT_GT(flowed[1], 20);
  EXPECT_LT(worst[0], 1e-12);
  EXPECT_LT(worst[1], 1e-12);
}

}  // namespace
