// Elastic wave in an FE bar, through the whole time loop on 1 and 2 ranks: a steel bar of hexahedra
// (1 mm elements, 2 x 2 x 100) with its lateral velocities held at zero (uniaxial strain) is driven
// at z = 0 by its end nodes moving at 10 m/s. The compression front, where the nodal velocity is
// half the piston's, moves at c_L = sqrt(E (1 - nu) / ((1 + nu)(1 - 2 nu) rho)) = 6001 m/s (E = 210
// GPa, nu = 0.3, rho = 7850): measured at 10 us within 3 %, and the particle velocity behind it is
// the piston's.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr const char* kDeck = R"(
[run]
end_time = 10e-6
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "bar"
material = "steel"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [2e-3, 2e-3, 100e-3] }
[[boundary]]
body = "bar"
fix = ["x", "y"]
[[boundary]]
body = "bar"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, 1e-6] }
fix = ["z"]
velocity = [0, 0, 10]
)";

TEST(FemElasticWave, FrontMovesAtLongitudinalSpeed) {
  const std::string dir = hvi::test::scratch_dir("fem_elastic_wave_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "bar.toml", kDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  const double end = model.run.end_time;
  while (sim.clock().time < end * (1.0 - 1e-12)) {
    sim.compute_forces();
    sim.kick(false);
    sim.drift();
  }
  const auto nodes = hvi::test::gather_nodes(sim);
  if (hvi::test::comm_rank() != 0) return;
  // Mean axial velocity of the nodes of each cross-section, along the bar.
  std::map<long, std::pair<double, int>> section;
  for (std::size_t i = 0; i < nodes.id.size(); ++i) {
    auto& s = section[std::lround(nodes.position[3 * i + 2] * 1e4)];  // sections 1 mm apart, 0.1 mm bins
    s.first += nodes.velocity[3 * i + 2];
    s.second += 1;
  }
  std::vector<double> z, v;
  for (const auto& [key, s] : section) {
    z.push_back(key * 1e-4);
    v.push_back(s.first / s.second);
  }
  // The front: the first section, from the far end back, whose velocity reaches 5 m/s, interpolated.
  double front = 0.0;
  for (std::size_t k = z.size() - 1; k > 0; --k)
    if (v[k - 1] >= 5.0 && v[k] < 5.0) {
      front = z[k - 1] + (v[k - 1] - 5.0) / (v[k - 1] - v[k]) * (z[k] - z[k - 1]);
      break;
    }
  const double nu = 0.3, E = 210e9, rho = 7850;
  const double c = std::sqrt(E * (1 - nu) / ((1 + nu) * (1 - 2 * nu) * rho));
  const double speed = front / sim.clock().time;
  std::printf("FE elastic wave on %d ranks: front at %.3f mm after %.2f us, speed %.1f m/s, c_L %.1f m/s, "
              "error %+.2f %%; velocity at mid-distance %.3f m/s (%lld steps)\n",
              hvi::test::comm_size(), front * 1e3, sim.clock().time * 1e6, speed, c, 100 * (speed / c - 1),
              v[v.size() * 30 / 100], static_cast<long long>(sim.clock().step));
  EXPECT_NEAR(speed / c, 1.0, 0.03);
  EXPECT_NEAR(v[v.size() * 30 / 100], 10.0, 0.3);  // at 30 mm, behind the front
}

}  // namespace
