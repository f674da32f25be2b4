// Failed SPH material carries compression (no shear, no tension; pair_activity.hpp), as comminuted
// material under a penetrator does.
//
// Confined column: a failed column (fluid-like, no shear) of elastic steel in a box of walls, under
// an intact piston of the same steel (one body) moving down at 20 m/s. The compression wave the piston
// sends into the column has the pressure and particle velocity of the impedance match of the two
// (hand calculation below): the failed column holds the load. The piston stops and rebounds, and the
// total energy is conserved within 1 %. With failed particles cut from their pairs (the thesis's
// 3.3.5), the column carries no pressure and the piston falls through it.
//
// Failed plate: an intact SPH cylinder at 200 m/s on a plate whose particles have all failed, in the
// default particle penalty contact of two SPH solids: the projectile never emerges below the plate
// material in its path, loses momentum to it (the plate is a fluid layer that must be pushed ahead)
// and total momentum is conserved. Without failed particles as contact slaves it passes through.
// Both run without the viscosity's Balsara switch, so that the column's wave is the one the
// standard viscosity damps: with the switch (the default) the column rings more behind the front and
// the 2 mm probe reads its pressure and velocity 5-7 % apart.
// ranks: 1 2
#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "hvi/driver/simulation.hpp"
#include "hvi/sph/pair_activity.hpp"
#include "test_support.hpp"

namespace {

constexpr double kDensity = 7800.0, kBulk = 160e9, kShear = 80e9;

constexpr const char* kColumnDeck = R"(
[run]
end_time = 20e-6
[sph]
viscosity = { switch = "none" }
[[material]]
name = "steel"
density = 7800
elastic = { shear_modulus = 80e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "elastic" }
[[body]]
name = "column"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [6e-3, 6e-3, 50e-3] }
[[wall]]
point = [0, 0, 0]
normal = [0, 0, 1]
penalty = 50.0
[[wall]]
point = [0, 0, 0]
normal = [1, 0, 0]
penalty = 50.0
[[wall]]
point = [6e-3, 0, 0]
normal = [-1, 0, 0]
penalty = 50.0
[[wall]]
point = [0, 0, 0]
normal = [0, 1, 0]
penalty = 50.0
[[wall]]
point = [0, 6e-3, 0]
normal = [0, -1, 0]
penalty = 50.0
)";

constexpr double kInterface = 20e-3, kPistonSpeed = 20.0;  // a 20 mm column under a 30 mm piston

// Sums over the owned particles of every rank whose initial z is in [z0, z1): mass, z-momentum,
// mass-weighted pressure.
struct Slab {
  double mass = 0, momentum = 0, pressure = 0;
};
Slab sum_slab(const hvi::driver::Simulation& sim, double z0, double z1) {
  const hvi::sph::ParticleSet& p = sim.particles();
  const auto x0 = p.f64(p.col.initial_position), v = p.f64(p.col.velocity);
  const auto m = p.f64(p.col.mass), pressure = p.f64(p.col.pressure);
  double s[3] = {0, 0, 0};
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    if (x0[3 * i + 2] < z0 || x0[3 * i + 2] >= z1) continue;
    s[0] += m[i];
    s[1] += m[i] * v[3 * i + 2];
    s[2] += m[i] * pressure[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, s, 3, MPI_DOUBLE, MPI_SUM, sim.comm());
  return {s[0], s[1], s[2]};
}

TEST(SphFailedMaterial, ConfinedFailedColumnCarriesThePistonsLoad) {
  const std::string dir = hvi::test::scratch_dir("failed_column_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "column.toml", kColumnDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  {
    hvi::sph::ParticleSet& p = sim.particles();
    const auto x = p.f64(p.col.position);
    auto v = p.f64(p.col.velocity);
    auto failed = p.u8(p.col.failed);
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      if (x[3 * i + 2] < kInterface) failed[i] = hvi::sph::Failed;
      else v[3 * i + 2] = -kPistonSpeed;
    }
  }
  // Impedance match (hand calculation): the piston is in uniaxial strain between the side walls
  // (wave speed c_L = sqrt((K + 4G/3)/rho)), the failed column has no shear (c_B = sqrt(K/rho)). The
  // interface moves at u = Z_L v / (Z_L + Z_B) and the column's pressure behind the front is Z_B u.
  const double z_l = std::sqrt(kDensity * (kBulk + 4.0 * kShear / 3.0)), z_b = std::sqrt(kDensity * kBulk);
  const double u = z_l * kPistonSpeed / (z_l + z_b), p_expected = z_b * u;
  // Probe the column's middle (10-12 mm) once the front has passed it (it reaches z = 10 mm after
  // 10 mm / c_B = 2.2 us; SPH smears a front over about 2h, 0.6 us here) and before anything else
  // comes back: the echo from the wall reaches z = 12 mm after 28 mm / c_B = 6.2 us (the release
  // from the piston's top is back at the interface after 2 x 30 mm / c_L = 10 us).
  const double c_b = std::sqrt(kBulk / kDensity);
  const double probe_begin = 10e-3 / c_b + 0.8e-6, probe_end = 28e-3 / c_b - 0.6e-6;
  double pressure_sum = 0, velocity_sum = 0, piston_pressure_sum = 0;
  double e0 = 0, worst_energy = 0, piston_rebound = -HUGE_VAL;
  int probes = 0;
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    const auto& t = sim.totals();
    const double e = t.kinetic + t.internal + t.contact;
    if (sim.clock().step == 0) e0 = e;
    worst_energy = std::max(worst_energy, std::abs(e - e0) / e0);
    const double time = sim.clock().time;
    if (time > probe_begin && time < probe_end) {
      const Slab middle = sum_slab(sim, 10e-3, 12e-3);
      pressure_sum += middle.pressure / middle.mass;
      velocity_sum += middle.momentum / middle.mass;
      const Slab piston = sum_slab(sim, 22e-3, 24e-3);
      piston_pressure_sum += piston.pressure / piston.mass;
      ++probes;
    }
    const Slab piston = sum_slab(sim, kInterface, 1.0);
    piston_rebound = std::max(piston_rebound, piston.momentum / piston.mass);
    if (last) break;
    sim.drift();
  }
  ASSERT_GT(probes, 10);
  const double pressure = pressure_sum / probes, velocity = -velocity_sum / probes;
  // The piston's axial stress: sigma_zz = p (K + 4G/3) / K in uniaxial strain.
  const double piston_stress = piston_pressure_sum / probes * (kBulk + 4.0 * kShear / 3.0) / kBulk;
  if (hvi::test::comm_rank() == 0)
    std::printf("column middle: pressure %.1f MPa, velocity %.2f m/s (Z_B v = %.1f MPa); piston stress %.1f MPa; "
                "impedance match %.1f MPa, %.2f m/s; piston rebounds at %.1f m/s; energy error %.1e\n",
                pressure * 1e-6, velocity, z_b * velocity * 1e-6, piston_stress * 1e-6, p_expected * 1e-6, u,
                piston_rebound, worst_energy);
  // The column carries the stress the piston applies, as a fluid of bulk modulus K.
  EXPECT_NEAR(pressure, piston_stress, 0.05 * piston_stress) << "the failed column must carry the load";
  EXPECT_NEAR(pressure, z_b * velocity, 0.05 * pressure) << "a failed column is a fluid of bulk modulus K";
  // Less than the impedance match gives: where intact particles meet failed ones the pairs act
  // through one side only, a softer layer that takes 14 % off the transmitted wave at 1 mm spacing
  // (measured; a regression band, not a hand value). Cut pairs would transmit nothing.
  EXPECT_GT(pressure, 0.8 * p_expected);
  EXPECT_LT(pressure, 1.05 * p_expected);
  EXPECT_GT(piston_rebound, 0.5 * kPistonSpeed) << "the piston must bounce off the failed column";
  EXPECT_LT(worst_energy, 0.01);
}

constexpr const char* kPlateDeck = R"(
[run]
end_time = 30e-6
[sph]
viscosity = { switch = "none" }
[[material]]
name = "steel"
density = 7800
elastic = { shear_modulus = 80e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "linear_hardening", yield_stress = 1e9 }
[[body]]
name = "projectile"
material = "steel"
spacing = 1e-3
distribution = "cylindrical"
shape = { kind = "cylinder", radius = 3e-3, length = 6e-3, base = [0, 0, 4.5e-3], axis = [0, 0, 1] }
velocity = [0, 0, -200]
[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-8e-3, -8e-3, 0], max = [8e-3, 8e-3, 3e-3] }
)";

TEST(SphFailedMaterial, ProjectileCannotPassThroughFailedPlate) {
  const std::string dir = hvi::test::scratch_dir("failed_plate_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "plate.toml", kPlateDeck);
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  {
    hvi::sph::ParticleSet& p = sim.particles();
    const auto body = p.i32(p.col.body);
    auto failed = p.u8(p.col.failed);
    for (std::size_t i = 0; i < p.n_owned; ++i)
      if (body[i] == 1) failed[i] = hvi::sph::Failed;
  }
  const double v0 = 200.0;
  double worst = -HUGE_VAL, p0 = 0.0, worst_momentum = 0.0;
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    // The lowest projectile particle and the lowest plate particle in the projectile's path (r < 3 mm).
    const hvi::sph::ParticleSet& p = sim.particles();
    const auto x = p.f64(p.col.position), v = p.f64(p.col.velocity), m = p.f64(p.col.mass);
    const auto body = p.i32(p.col.body);
    double low[2] = {std::numeric_limits<double>::max(), std::numeric_limits<double>::max()};
    double momentum = 0.0;
    for (std::size_t i = 0; i < p.n_owned; ++i) {
      momentum += m[i] * v[3 * i + 2];
      if (body[i] == 0) low[0] = std::min(low[0], x[3 * i + 2]);
      else if (std::hypot(x[3 * i], x[3 * i + 1]) < 3e-3) low[1] = std::min(low[1], x[3 * i + 2]);
    }
    MPI_Allreduce(MPI_IN_PLACE, low, 2, MPI_DOUBLE, MPI_MIN, sim.comm());
    MPI_Allreduce(MPI_IN_PLACE, &momentum, 1, MPI_DOUBLE, MPI_SUM, sim.comm());
    if (sim.clock().step == 0) p0 = momentum;
    worst_momentum = std::max(worst_momentum, std::abs(momentum - p0) / std::abs(p0));
    worst = std::max(worst, low[1] - low[0]);  // > 0: the projectile is below the plate in its path
    if (last) break;
    sim.drift();
  }
  const double v_projectile = -sim.body_totals()[0].velocity[2];
  if (hvi::test::comm_rank() == 0)
    std::printf("projectile: lowest particle %.2f mm above the plate's lowest in its path at worst, "
                "%.1f m/s at the end; momentum error %.1e\n",
                -worst * 1e3, v_projectile, worst_momentum);
  EXPECT_LT(worst, 0.0) << "the projectile went through the failed plate";
  // Cut from its pairs and out of the contact, the plate takes nothing (200 m/s at the end).
  EXPECT_LT(v_projectile, 0.95 * v0) << "the failed plate must take momentum from the projectile";
  EXPECT_LT(worst_momentum, 1e-9);
}

}  // namespace
