// An elastic compression wave travels at the right speed (issue: within 3 %). decks/elastic_bar.toml
// drives a steel bar in uniaxial strain with a 10 m/s piston; the front (where the cross-section
// mean velocity passes half the piston speed) must move at c_L = sqrt((K + 4/3 G) / rho), computed
// here from E, nu and rho, and the material behind it must move with the piston and carry the
// stress rho c_L v of the one-dimensional wave.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>

#include "hvi/deck/parser.hpp"
#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr double kE = 210e9, kNu = 0.3, kRho = 7850.0, kPiston = 10.0;

struct Profile {
  std::vector<double> velocity;  // cross-section mean, per slab
  std::vector<double> stress_xx; // cross-section mean sigma_xx, per slab
};

Profile slab_profile(hvi::driver::Simulation& sim, double slab, int slabs) {
  const auto& p = sim.particles();
  const auto x = p.f64(p.col.position);
  const auto s = p.f64(p.col.stress_dev);
  const auto pressure = p.f64(p.col.pressure);
  const auto& v = sim.velocity_at_step();
  std::vector<double> local(3 * slabs, 0.0), global(3 * slabs, 0.0);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    const int k = std::clamp(static_cast<int>(x[3 * i] / slab), 0, slabs - 1);
    local[3 * k] += v[3 * i];
    local[3 * k + 1] += s[6 * i] - pressure[i];
    local[3 * k + 2] += 1.0;
  }
  MPI_Allreduce(local.data(), global.data(), 3 * slabs, MPI_DOUBLE, MPI_SUM, sim.comm());
  Profile profile;
  for (int k = 0; k < slabs; ++k) {
    profile.velocity.push_back(global[3 * k] / global[3 * k + 2]);
    profile.stress_xx.push_back(global[3 * k + 1] / global[3 * k + 2]);
  }
  return profile;
}

// Position of the foremost crossing of half the piston speed (linear interpolation between slabs).
double front_position(const Profile& profile, double slab) {
  const double half = 0.5 * kPiston;
  for (int k = static_cast<int>(profile.velocity.size()) - 1; k > 0; --k) {
    const double ahead = profile.velocity[k], behind = profile.velocity[k - 1];
    if (behind >= half && ahead < half) return (k - 0.5 + (behind - half) / (behind - ahead)) * slab;
  }
  return 0.0;
}

TEST(SphElasticWave, FrontTravelsAtLongitudinalWaveSpeed) {
  hvi::deck::ParseOptions options;
  options.include_dirs = hvi::deck::default_include_dirs();
  const hvi::deck::Model model = hvi::deck::parse_deck(std::string(HVI_SOURCE_DIR) + "/decks/elastic_bar.toml",
                                                       hvi::deck::local_file_reader(), options);
  const double K = kE / (3.0 * (1.0 - 2.0 * kNu)), G = kE / (2.0 * (1.0 + kNu));
  const double c_l = std::sqrt((K + 4.0 / 3.0 * G) / kRho);  // 6001 m/s
  const double slab = 2e-3;
  const int slabs = 100;

  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  std::vector<double> t, front;
  Profile profile;
  while (sim.clock().time < model.run.end_time) {
    sim.compute_forces();
    sim.kick(false);
    profile = slab_profile(sim, slab, slabs);
    // Fit the front from a fifth of the run on, when it has left the piston behind.
    if (sim.clock().time > 0.2 * model.run.end_time) {
      t.push_back(sim.clock().time);
      front.push_back(front_position(profile, slab));
    }
    sim.drift();
  }
  // Least-squares slope of front(t).
  double st = 0, sf = 0, stt = 0, stf = 0;
  const double n = static_cast<double>(t.size());
  for (std::size_t i = 0; i < t.size(); ++i) {
    st += t[i];
    sf += front[i];
    stt += t[i] * t[i];
    stf += t[i] * front[i];
  }
  const double speed = (n * stf - st * sf) / (n * stt - st * st);
  EXPECT_NEAR(speed / c_l, 1.0, 0.03) << "front speed " << speed << " m/s, c_L " << c_l << " m/s";

  // Behind the front (a third of the way to it) the bar moves with the piston under the wave stress.
  const int behind = static_cast<int>(front.back() / slab / 3.0);
  EXPECT_NEAR(profile.velocity[behind], kPiston, 0.05 * kPiston);
  EXPECT_NEAR(-profile.stress_xx[behind] / (kRho * c_l * kPiston), 1.0, 0.05);
  if (hvi::test::comm_rank() == 0)
    std::printf("front speed %.1f m/s, c_L %.1f m/s (%.2f %%); stress behind %.4g Pa vs %.4g Pa\n", speed, c_l,
                100.0 * (speed / c_l - 1.0), -profile.stress_xx[behind], kRho * c_l * kPiston);
}

}  // namespace
