// Angular momentum in SPH (the SPH issue). history.csv reports angular_momentum_x/y/z about the
// origin; this test checks that figure against a separate sum of m x × v^n over the particles and
// measures its drift in two runs:
//   - a spinning elastic steel cylinder (radius 4 mm, 80 m/s at the rim), free in space, for 20 us.
//     The corrected gradient is exact for a linear velocity field, so a rigid spin has no strain
//     rate, hence no stress and no torque, and no pair approaches (no viscosity): angular momentum is
//     conserved to round-off (measured 4e-11). The plain form (gradient_correction = false) is not
//     exact at the free surface: the same spin strains the body and loses 70 % of its angular
//     momentum into elastic energy in 36 us (docs/measurements.md);
//   - an oblique impact: a steel sphere at 300 m/s, 45 degrees off the normal, on a free steel block,
//     in the default particle penalty contact, for 15 us. A pair's stress force
//     (sigma_a B_a + sigma_b B_b) grad W is not along the line between the particles once the stress
//     is not a pressure, so the drift is small but not round-off: 4.8e-6 of |L| measured; the bound
//     is that times about six (a regression band, not a hand value).
// ranks: 1 2
// sanitized: no (39 s under the sanitizers against 11 s; the same SPH sums run sanitized in
// sph_rank_equivalence and sph_elastic_wave)
#include <gtest/gtest.h>

#include <array>
#include <cmath>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kMaterial = R"(
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
)";

struct Drift {
  double worst = 0.0;     // largest |L(t) - L(0)| / |L(0)|
  double reported = 0.0;  // largest |L_history - sum m x × v| / |L(0)|
};

// The angular momentum about the origin, summed here from the particles' positions and synchronised
// velocities v^n, over every rank.
std::array<double, 3> summed_angular_momentum(const hvi::driver::Simulation& sim) {
  const hvi::sph::ParticleSet& p = sim.particles();
  const auto x = p.f64(p.col.position), m = p.f64(p.col.mass);
  const std::vector<double>& v = sim.velocity_at_step();
  std::array<double, 3> L{0, 0, 0};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const double* xi = &x[3 * i];
    const double* vi = &v[3 * i];
    L[0] += m[i] * (xi[1] * vi[2] - xi[2] * vi[1]);
    L[1] += m[i] * (xi[2] * vi[0] - xi[0] * vi[2]);
    L[2] += m[i] * (xi[0] * vi[1] - xi[1] * vi[0]);
  }
  MPI_Allreduce(MPI_IN_PLACE, L.data(), 3, MPI_DOUBLE, MPI_SUM, sim.comm());
  return L;
}

double norm(const std::array<double, 3>& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }

Drift run(const std::string& name, const std::string& deck) {
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, name + ".toml", deck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  Drift d;
  std::array<double, 3> L0{};
  double scale = 0.0;
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    const std::array<double, 3> L = sim.totals().angular_momentum;
    if (sim.clock().step == 0) {
      L0 = L;
      scale = norm(L0);
    }
    d.worst = std::max(d.worst, norm({L[0] - L0[0], L[1] - L0[1], L[2] - L0[2]}) / scale);
    if (last) {
      const std::array<double, 3> independent = summed_angular_momentum(sim);
      d.reported = norm({L[0] - independent[0], L[1] - independent[1], L[2] - independent[2]}) / scale;
      break;
    }
    sim.drift();
  }
  return d;
}

std::string spinning_cylinder() {
  return std::string("[run]\nend_time = 20e-6\n") + kMaterial + R"(
[[body]]
name = "cylinder"
material = "steel"
spacing = 0.5e-3
distribution = "cylindrical"
shape = { kind = "cylinder", radius = 4e-3, length = 4e-3, base = [1e-3, 2e-3, 0], axis = [0, 0, 1] }
[[initial]]
body = "cylinder"
angular_velocity = [0, 0, 2e4]
center = [1e-3, 2e-3, 0]
)";
}

TEST(SphAngularMomentum, SpinningElasticCylinder) {
  const Drift spin = run("spin", spinning_cylinder());
  if (hvi::test::comm_rank() == 0)
    std::printf("spinning cylinder, 20 us: angular momentum drift %.2e; reported vs summed here %.1e\n", spin.worst,
                spin.reported);
  EXPECT_LT(spin.reported, 1e-12) << "history's angular momentum must be sum m x × v";
  EXPECT_LT(spin.worst, 1e-9) << "a rigid spin must keep its angular momentum";
}

TEST(SphAngularMomentum, ObliqueImpactOnAFreeBlock) {
  const std::string deck = std::string("[run]\nend_time = 15e-6\n") + kMaterial + R"(
[[body]]
name = "sphere"
material = "steel"
spacing = 0.5e-3
distribution = "cylindrical"
shape = { kind = "sphere", radius = 3e-3, center = [-2e-3, 0, 3.8e-3] }
velocity = [212.13, 0, -212.13]
[[body]]
name = "block"
material = "steel"
spacing = 0.5e-3
shape = { kind = "box", min = [-8e-3, -6e-3, -4e-3], max = [8e-3, 6e-3, 0] }
)";
  const Drift impact = run("oblique", deck);
  if (hvi::test::comm_rank() == 0)
    std::printf("oblique impact, 15 us: angular momentum drift %.2e of |L|; reported vs independent sum %.1e\n",
                impact.worst, impact.reported);
  EXPECT_LT(impact.reported, 1e-12);
  EXPECT_LT(impact.worst, 3e-5);
}

}  // namespace
