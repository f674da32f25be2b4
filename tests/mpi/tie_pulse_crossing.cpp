// An elastic pulse crosses a tied SPH/FE interface (the hybrid issue; thesis 4.3): a bar in uniaxial
// strain (lateral velocities held at 0), SPH steel from z = 0 to 100 mm tied at z = 100 mm to an FE
// bar beyond it, 1 mm spacing. A smooth velocity pulse (five 2 mm slabs, 0.25 to 1 m/s) at z = 60-70
// mm splits into two halves; the right-going one meets the interface at 5-6.7 us. At t = 8 us its
// reflection is in the SPH between z = 70 and 98.5 mm (the left-going half is below 22 mm, the tied
// layer at 99-100 mm moves with the FE face) and its transmitted part is in the FE bar. For a
// travelling wave kinetic and strain energy are equal, so the reflected share of the energy is
//   R / (R + T),  R = kinetic energy of the free particles in (70, 98.5) mm, T = of the FE nodes.
// One material: R / (R + T) < 2 % (the exact value is 0). Steel into aluminium: the reflection
// coefficient of the stress, -sign(v_reflected) sqrt(R / (R + T)), within 10 % of
// (Z2 - Z1) / (Z2 + Z1), Z = rho c_L with c_L^2 = (K + 4 G / 3) / rho (-0.466).
// The viscosity runs without the Balsara switch: with it (the default) the pulse's own dispersive
// tail, which stays in (70, 98.5) mm, is damped less and counts as reflection (2.6 % instead of
// 0.5 % with one material), a measure of the SPH wave, not of the tie.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

std::string deck(const std::string& fe_material) {
  std::string text = R"(
[run]
end_time = 8e-6
[sph]
viscosity = { switch = "none" }
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[material]]
name = "far"
include = "materials/)" + fe_material + R"("
[[body]]
name = "sph"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [5e-3, 5e-3, 100e-3] }
[[body]]
name = "fe"
material = "far"
method = "fem"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 100e-3], max = [5e-3, 5e-3, 140e-3] }
[[contact]]
bodies = ["sph", "fe"]
kind = "tied"
[[boundary]]
body = "sph"
fix = ["x", "y"]
[[boundary]]
body = "fe"
fix = ["x", "y"]
)";
  const double speeds[5] = {0.25, 0.75, 1.0, 0.75, 0.25};
  for (int k = 0; k < 5; ++k)
    text += "[[initial]]\nbody = \"sph\"\nregion = { kind = \"box\", min = [-1, -1, " + std::to_string(60e-3 + 2e-3 * k) +
            "], max = [1, 1, " + std::to_string(62e-3 + 2e-3 * k) + "] }\nvelocity = [0, 0, " +
            std::to_string(speeds[k]) + "]\n";
  return text;
}

struct Split {
  double reflected = 0.0, transmitted = 0.0, reflected_velocity = 0.0;
  std::int64_t tied = 0;
};

Split cross(const std::string& name, const std::string& fe_material) {
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "pulse.toml", deck(fe_material));
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    if (last) break;
    sim.drift();
  }
  const hvi::sph::ParticleSet& p = sim.particles();
  const auto x = p.f64(p.col.position), m = p.f64(p.col.mass);
  const auto tie = p.table.get<std::int64_t>(p.col.tie_segment);
  const std::vector<double>& v = sim.velocity_at_step();
  double local[4] = {0, 0, 0, 0};  // reflected energy, momentum, mass, tied count
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    local[3] += tie[i] != 0;
    const double z = x[3 * i + 2];
    if (tie[i] != 0 || z < 70e-3 || z > 98.5e-3) continue;
    local[0] += 0.5 * m[i] * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
    local[1] += m[i] * v[3 * i + 2];
    local[2] += m[i];
  }
  MPI_Allreduce(MPI_IN_PLACE, local, 4, MPI_DOUBLE, MPI_SUM, MPI_COMM_WORLD);
  return {local[0], sim.totals().body_kinetic[1], local[1] / local[2], std::llround(local[3])};
}

TEST(TiePulseCrossing, OneMaterialCrossesWithoutReflection) {
  const Split s = cross("tie_pulse_same", "steel_elastic.toml");
  const double share = s.reflected / (s.reflected + s.transmitted);
  if (hvi::test::comm_rank() == 0)
    std::printf("steel/steel: %lld tied particles, reflected %.4e J, transmitted %.4e J: %.2f %% reflected\n",
                static_cast<long long>(s.tied), s.reflected, s.transmitted, 100 * share);
  EXPECT_EQ(s.tied, 25) << "the layer of particles within one spacing of the FE face";
  EXPECT_GT(s.transmitted, 0.0);
  EXPECT_LT(share, 0.02);
}

TEST(TiePulseCrossing, SteelIntoAluminiumReflectsAsTheImpedancesSay) {
  const Split s = cross("tie_pulse_alu", "aluminium_6061_linear_hardening.toml");
  // Z = rho c_L: steel_elastic (E 210 GPa, nu 0.3, 7850) and the aluminium's Mie-Gruneisen bulk
  // modulus rho c0^2 with its shear modulus (c0 5240, G 26 GPa, 2703).
  const double steel_modulus = 210e9 * 0.7 / (1.3 * 0.4), z1 = std::sqrt(steel_modulus * 7850);
  const double alu_modulus = 2703 * 5240.0 * 5240.0 + 4.0 / 3.0 * 26e9, z2 = std::sqrt(alu_modulus * 2703);
  const double expected = (z2 - z1) / (z2 + z1);
  const double measured = -std::copysign(std::sqrt(s.reflected / (s.reflected + s.transmitted)), s.reflected_velocity);
  if (hvi::test::comm_rank() == 0)
    std::printf("steel/aluminium: reflection coefficient %.4f, (Z2 - Z1)/(Z2 + Z1) = %.4f (%+.1f %%)\n", measured,
                expected, 100 * (measured / expected - 1));
  EXPECT_NEAR(measured / expected, 1.0, 0.10);
}

}  // namespace
