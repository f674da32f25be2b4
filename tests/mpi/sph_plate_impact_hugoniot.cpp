// Issue 4: "a 1D symmetric plate impact in uniaxial strain gives the particle velocity and the shock
// speed c0 + s up of the EOS within 2-3 %". A copper flyer at 1000 m/s hits a copper target at rest
// (strength none, Mie-Grueneisen 2.4.12 with c0 = 3940 m/s, s1 = 1.489), lateral velocities held at
// zero. By symmetry the shocked material moves at up = 500 m/s, and the Mie-Grueneisen form is built
// so that its principal Hugoniot is Us = c0 + s1 up = 4684.5 m/s (thesis 2.4.2-2.4.12). The flyer is
// thick enough that the release from its rear face has not reached the target by the end (4 us).
// The shocked material's specific internal energy is up^2 / 2 = 125 kJ/kg (the Rankine-Hugoniot
// energy jump from rest), within the SPH shock's own error (below). Both energy updates ([sph]
// energy): the material update's books gain 4.6e-3 of the impact energy (first order in dt); the
// compatible update keeps them to round-off.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr double kC0 = 3940.0, kS1 = 1.489, kImpact = 1000.0;

constexpr const char* kDeck = R"(
[run]
end_time = 4e-6
[sph]
energy = "ENERGY"
[[material]]
name = "copper"
density = 8960
eos = { kind = "mie_gruneisen", c0 = 3940, s1 = 1.489, gamma0 = 2.02 }
strength = { kind = "none" }
[[body]]
name = "flyer"
material = "copper"
spacing = 0.5e-3
shape = { kind = "box", min = [-16e-3, 0, 0], max = [0, 5e-3, 5e-3] }
velocity = [1000, 0, 0]
[[body]]
name = "target"
material = "copper"
spacing = 0.5e-3
shape = { kind = "box", min = [0, 0, 0], max = [30e-3, 5e-3, 5e-3] }
[[boundary]]
body = "flyer"
fix = ["y", "z"]
[[boundary]]
body = "target"
fix = ["y", "z"]
)";

class SphPlateImpact : public ::testing::TestWithParam<const char*> {};

TEST_P(SphPlateImpact, ShockStateMatchesTheHugoniot) {
  const std::string energy = GetParam();
  const std::string dir =
      hvi::test::scratch_dir("plate_impact_" + energy + "_np" + std::to_string(hvi::test::comm_size()));
  std::string deck = kDeck;
  deck.replace(deck.find("ENERGY"), 6, energy);
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "impact.toml", deck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  const double slab = 0.5e-3;
  const int slabs = 60;  // the target, x in [0, 30 mm] (it barely moves in 4 us)
  const double up = 0.5 * kImpact, us = kC0 + kS1 * up;
  std::vector<double> t, front, behind;
  double worst_error = 0.0, heat_behind = 0.0;
  while (sim.clock().time < model.run.end_time) {
    sim.compute_forces();
    sim.kick(false);
    worst_error = std::max(worst_error, std::abs(sim.totals().energy_error));
    // Mean x-velocity of the target's particles per slab of initial position.
    const auto& p = sim.particles();
    const auto x0 = p.f64(p.col.initial_position);
    const auto body = p.i32(p.col.body);
    const auto& v = sim.velocity_at_step();
    const auto e = p.f64(p.col.internal_energy);
    std::vector<double> local(3 * slabs, 0.0), global(3 * slabs);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (body[i] != 1) continue;
      const int k = std::clamp(static_cast<int>(x0[3 * i] / slab), 0, slabs - 1);
      local[2 * k] += v[3 * i];
      local[2 * k + 1] += 1.0;
      local[2 * slabs + k] += e[i];
    }
    MPI_Allreduce(local.data(), global.data(), 3 * slabs, MPI_DOUBLE, MPI_SUM, sim.comm());
    // The front: the foremost slab whose velocity passes up / 2 (interpolated); material position
    // of the front, in the target's initial coordinates, so this measures the shock speed relative
    // to the unshocked target (at rest), as Us is defined.
    double position = 0.0;
    for (int k = slabs - 1; k > 0; --k) {
      const double ahead = global[2 * k] / global[2 * k + 1], inside = global[2 * k - 2] / global[2 * k - 1];
      if (inside >= 0.5 * up && ahead < 0.5 * up) {
        position = (k - 0.5 + (inside - 0.5 * up) / (inside - ahead)) * slab;
        break;
      }
    }
    if (sim.clock().time > 1e-6) {
      t.push_back(sim.clock().time);
      front.push_back(position);
      // Particle velocity well behind the front: the slabs between a third and two thirds of it.
      double sum = 0.0, count = 0.0, heat = 0.0;
      for (int k = static_cast<int>(position / slab / 3.0); k < static_cast<int>(2.0 * position / slab / 3.0); ++k) {
        sum += global[2 * k];
        count += global[2 * k + 1];
        heat += global[2 * slabs + k];
      }
      behind.push_back(sum / count);
      heat_behind = heat / count;
    }
    sim.drift();
  }
  // The front position in initial (Lagrangian) coordinates advances at Us (rho0 Us = rho (Us - up)).
  double st = 0, sf = 0, stt = 0, stf = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sf += front[i];
    stt += t[i] * t[i];
    stf += t[i] * front[i];
  }
  const double speed = (n * stf - st * sf) / (n * stt - st * st);
  EXPECT_NEAR(speed / us, 1.0, 0.03) << "shock speed " << speed << " m/s, Hugoniot " << us;
  EXPECT_NEAR(behind.back() / up, 1.0, 0.02) << "particle velocity " << behind.back() << " m/s";
  const double jump = 0.5 * up * up;
  // Measured +3.6 % (material update) and +2.9 % (compatible), the same at cfl 0.3, 0.15 and 0.075:
  // a spatial error of the SPH shock, not of the time integration. Its density is 0.07 % below the
  // Hugoniot's, and through the Mie-Grueneisen Gamma rho0 that is 4-5 % of the energy.
  EXPECT_NEAR(heat_behind / jump, 1.0, 0.05) << "internal energy " << heat_behind << " J/kg";
  if (energy == "compatible") {
    EXPECT_LT(worst_error, 1e-11);
  }
  if (hvi::test::comm_rank() == 0)
    std::printf("%s energy: shock speed %.1f m/s vs c0 + s up = %.1f (%+.2f %%); particle velocity %.1f m/s vs "
                "%.1f (%+.2f %%); internal energy %.0f J/kg vs up^2/2 = %.0f (%+.2f %%); worst energy error %.2e\n",
                energy.c_str(), speed, us, 100.0 * (speed / us - 1.0), behind.back(), up,
                100.0 * (behind.back() / up - 1.0), heat_behind, jump, 100.0 * (heat_behind / jump - 1.0), worst_error);
}

INSTANTIATE_TEST_SUITE_P(EnergyUpdates, SphPlateImpact, ::testing::Values("material", "compatible"));

}  // namespace
