// The modifications of thesis 6.3.4 around the damage models: triaxiality cutoff, threshold strain,
// the coupling C_D (2.3.27, with Rittel's 4.1.19), failure at D_c, the spall pressure and the random
// initial damage D0 = D0max rand^2 (6.3.1).
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <set>

#include "hvi/material/damage.hpp"

namespace {

using hvi::deck::DamageKind;
using hvi::deck::DamageParams;
using hvi::material::accumulate_damage;
using hvi::material::damage_coupling;
using hvi::material::damage_failed;
using hvi::material::DamageInput;
using hvi::material::DamageState;
using hvi::material::initial_damage;
using hvi::material::MaterialModel;

// Johnson-Cook damage with only D1 (eps_f = 0.5 whatever the state), so that D = (damaging strain) / 0.5.
MaterialModel constant_failure_strain() {
  MaterialModel m;
  m.youngs_modulus = 210e9;
  m.poisson_ratio = 0.3;
  m.damage.kind = DamageKind::JohnsonCook;
  m.damage.D1 = 0.5;
  return m;
}

// Uniaxial tension of von Mises stress 1 GPa under p = -eta 1 GPa.
DamageInput state_at(double eta) {
  DamageInput in;
  in.stress_dev = {2e9 / 3.0, -1e9 / 3.0, -1e9 / 3.0, 0, 0, 0};
  in.pressure = -eta * 1e9;
  in.flow_stress = 1e9;
  in.plastic_strain_rate = 1.0;
  return in;
}

// Plastic increments of 0.01 from eps_p = `from` to `to`.
void strain(const MaterialModel& m, DamageInput in, double from, double to, DamageState& state) {
  const int steps = static_cast<int>(std::lround((to - from) / 0.01));
  for (int i = 0; i < steps; ++i) {
    in.plastic_increment = 0.01;
    in.plastic_strain = from + (i + 1) * 0.01;
    accumulate_damage(m, in, state);
  }
}

double damage_after(const MaterialModel& m, double eta, double total) {
  DamageState state;
  strain(m, state_at(eta), 0.0, total, state);
  return state.damage;
}

// ---------------------------------------------------------------- triaxiality cutoff

TEST(DamageModifiers, NoDamageBelowTheTriaxialityCutoff) {
  MaterialModel m = constant_failure_strain();
  m.damage.triaxiality_cutoff = -1.0 / 3.0;
  EXPECT_EQ(damage_after(m, -0.5, 0.2), 0.0);        // compression beyond uniaxial
  EXPECT_EQ(damage_after(m, -0.34, 0.2), 0.0);
  EXPECT_NEAR(damage_after(m, -0.33, 0.2), 0.4, 1e-12);  // just above the cutoff: full damage
  EXPECT_NEAR(damage_after(m, 0.5, 0.2), 0.4, 1e-12);
  m.damage.triaxiality_cutoff.reset();
  EXPECT_NEAR(damage_after(m, -0.5, 0.2), 0.4, 1e-12);  // no cutoff: compression damages too
}

// The cutoff holds for every model, also Rittel, whose plastic work still counts.
TEST(DamageModifiers, CutoffKeepsRittelsPlasticWork) {
  MaterialModel m;
  m.damage.kind = DamageKind::Rittel;
  m.damage.critical_strain = 0.05;
  m.damage.fracture_energy = 400e6;
  m.damage.triaxiality_cutoff = -1.0 / 3.0;
  DamageState state;
  strain(m, state_at(-1.0), 0.0, 0.2, state);
  EXPECT_EQ(state.damage, 0.0);
  EXPECT_NEAR(state.plastic_work, 1e9 * 0.2, 1e-3);
  EXPECT_NEAR(state.critical_work, 1e9 * 0.05, 1e-3);
  strain(m, state_at(0.0), 0.2, 0.3, state);  // tension again: dD = dW / (W_frac - W_crit)
  EXPECT_NEAR(state.damage, 1e9 * 0.1 / (400e6 - 50e6), 1e-12);
}

// ---------------------------------------------------------------- threshold strain

TEST(DamageModifiers, NoDamageBelowTheThresholdStrain) {
  MaterialModel m = constant_failure_strain();
  m.damage.threshold_strain = 0.105;  // inside the increment 0.10 -> 0.11
  DamageState state;
  strain(m, state_at(0.0), 0.0, 0.10, state);
  EXPECT_EQ(state.damage, 0.0);
  strain(m, state_at(0.0), 0.10, 0.11, state);
  EXPECT_NEAR(state.damage, 0.005 / 0.5, 1e-12);  // only the part above the threshold
  strain(m, state_at(0.0), 0.11, 0.30, state);
  EXPECT_NEAR(state.damage, (0.30 - 0.105) / 0.5, 1e-12);
}

// The threshold only delays damage; it adds to the initial damage like any increment.
TEST(DamageModifiers, DamageAddsToTheInitialDamage) {
  MaterialModel m = constant_failure_strain();
  m.damage.threshold_strain = 0.1;
  DamageState state;
  state.damage = 0.07;
  strain(m, state_at(0.0), 0.0, 0.3, state);
  EXPECT_NEAR(state.damage, 0.07 + 0.2 / 0.5, 1e-12);
}

TEST(DamageModifiers, NothingWithoutAPlasticIncrement) {
  MaterialModel m = constant_failure_strain();
  DamageInput in = state_at(1.0);
  in.plastic_strain = 0.3;
  DamageState state;
  accumulate_damage(m, in, state);
  EXPECT_EQ(state.damage, 0.0);
}

// ---------------------------------------------------------------- coupling (2.3.27, 4.1.19)

TEST(DamageModifiers, CouplingByHand) {
  DamageParams p;
  p.kind = DamageKind::Lemaitre;
  EXPECT_EQ(damage_coupling(p, 0.5), 1.0);  // c = 0: off
  p.coupling = 0.3;                          // the thesis's value (6.3.4 ii)
  EXPECT_EQ(damage_coupling(p, 0.0), 1.0);
  EXPECT_NEAR(damage_coupling(p, 0.5), 1.0 - 0.0992126, 1e-7);  // 0.5^(10/3) = 0.0992126
  EXPECT_NEAR(damage_coupling(p, 0.1), 1.0 - 4.6416e-4, 1e-8);  // 0.1^(10/3) = 4.6416e-4
  EXPECT_EQ(damage_coupling(p, 1.0), 0.0);
  p.coupling = 1.0;  // Dolinski and Rittel's strong coupling: 1 - D
  EXPECT_NEAR(damage_coupling(p, 0.35), 0.65, 1e-15);
  p.coupling = 2.0;
  EXPECT_NEAR(damage_coupling(p, 0.25), 0.5, 1e-15);
}

// Rittel softens by 1 - D^b (4.1.19) by itself, times 2.3.27 when a coupling is given.
TEST(DamageModifiers, RittelSoftensByItsOwnFactor) {
  DamageParams p;
  p.kind = DamageKind::Rittel;
  EXPECT_NEAR(damage_coupling(p, 0.3), 0.7, 1e-15);  // b = 1
  p.b = 2.0;
  EXPECT_NEAR(damage_coupling(p, 0.3), 0.91, 1e-15);
  p.coupling = 0.5;  // (1 - D^2)(1 - D^2)
  EXPECT_NEAR(damage_coupling(p, 0.3), 0.91 * 0.91, 1e-15);
  EXPECT_EQ(damage_coupling(p, 1.0), 0.0);
}

// ---------------------------------------------------------------- failure

TEST(DamageModifiers, DamageStopsAtTheCriticalDamageAndFails) {
  MaterialModel m = constant_failure_strain();
  m.damage.critical_damage = 0.6;
  DamageState state;
  strain(m, state_at(0.0), 0.0, 0.29, state);
  EXPECT_NEAR(state.damage, 0.58, 1e-12);
  EXPECT_FALSE(damage_failed(m.damage, state, 0.0));
  strain(m, state_at(0.0), 0.29, 0.5, state);
  EXPECT_EQ(state.damage, 0.6);
  EXPECT_TRUE(damage_failed(m.damage, state, 0.0));
}

TEST(DamageModifiers, SpallPressureFails) {
  DamageParams p;
  p.kind = DamageKind::Lemaitre;
  p.spall_pressure = -3e9;
  const DamageState intact;
  EXPECT_FALSE(damage_failed(p, intact, 1e9));
  EXPECT_FALSE(damage_failed(p, intact, -3e9));
  EXPECT_TRUE(damage_failed(p, intact, -3.0001e9));
  p.spall_pressure.reset();
  EXPECT_FALSE(damage_failed(p, intact, -1e12));
}

// ---------------------------------------------------------------- initial damage (6.3.1)

constexpr double kOrigin[3] = {0.0, 0.0, 0.0};  // without a grain size D0 ignores the position

// D0 = D0max rand^2 with rand uniform on [0, 1): D0 in [0, D0max), mean D0max / 3, variance
// D0max^2 (1/5 - 1/9); half the ids below D0max / 4 (rand < 1/2). Over N = 200000 ids the standard
// error of the mean is 0.1 sqrt(4/45) / sqrt(N) = 6.7e-5 and of the fraction 1.1e-3; we allow 5 of them.
TEST(DamageInitial, DistributionOfTheInitialDamage) {
  DamageParams p;
  p.initial_max = 0.1;
  const std::uint64_t n = 200000;
  double sum = 0.0, largest = 0.0;
  std::uint64_t below_quarter = 0;
  std::set<double> distinct;
  for (std::uint64_t id = 0; id < n; ++id) {
    const double d = initial_damage(p, id, kOrigin);
    ASSERT_GE(d, 0.0);
    ASSERT_LT(d, 0.1);
    sum += d;
    largest = std::max(largest, d);
    if (d < 0.025) ++below_quarter;
    if (id < 1000) distinct.insert(d);
  }
  EXPECT_NEAR(sum / n, 0.1 / 3.0, 5.0 * 0.1 * std::sqrt(4.0 / 45.0) / std::sqrt(double(n)));
  EXPECT_NEAR(double(below_quarter) / n, 0.5, 5.0 * 0.5 / std::sqrt(double(n)));
  EXPECT_GT(largest, 0.0999);
  EXPECT_EQ(distinct.size(), 1000u);
}

// The same id gives the same D0 (whatever else was asked before); only the id matters, and
// far-apart ids (the high bits) are mixed as well.
TEST(DamageInitial, ReproduciblePerId) {
  DamageParams p;
  p.initial_max = 0.3;
  const double first = initial_damage(p, 12345, kOrigin);
  for (std::uint64_t id = 0; id < 100; ++id) initial_damage(p, id, kOrigin);
  EXPECT_EQ(initial_damage(p, 12345, kOrigin), first);
  EXPECT_NE(initial_damage(p, 1ULL << 40, kOrigin), initial_damage(p, (1ULL << 40) + 1, kOrigin));
  DamageParams half = p;
  half.initial_max = 0.15;
  EXPECT_DOUBLE_EQ(initial_damage(half, 12345, kOrigin), 0.5 * first);  // D0max only scales
  p.initial_max = 0.0;
  EXPECT_EQ(initial_damage(p, 12345, kOrigin), 0.0);
}

// Seed 0 is the field earlier versions drew (the value below is theirs for id 12345); another seed is
// another realisation: other values, the same statistics (its mean over 200000 ids as above).
TEST(DamageInitial, SeedPicksAnotherRealisation) {
  DamageParams p;
  p.initial_max = 0.1;
  const double seed0 = initial_damage(p, 12345, kOrigin);
  EXPECT_EQ(seed0, 0.0017710198211035274);
  p.initial_seed = 1;
  EXPECT_NE(initial_damage(p, 12345, kOrigin), seed0);
  const std::uint64_t n = 200000;
  double sum = 0.0;
  for (std::uint64_t id = 0; id < n; ++id) sum += initial_damage(p, id, kOrigin);
  EXPECT_NEAR(sum / n, 0.1 / 3.0, 5.0 * 0.1 * std::sqrt(4.0 / 45.0) / std::sqrt(double(n)));
  p.initial_length = 3e-3;
  const double x[3] = {0.01, 0.02, 0.03};
  DamageParams other = p;
  other.initial_seed = 2;
  EXPECT_NE(initial_damage(p, 0, x), initial_damage(other, 0, x));
}

// With a grain size l the rand belongs to a grain, not to a point: the id no longer matters, and
// every grain is as likely to be weak as a point was. Points 10 l apart lie in different grains, so
// 20000 of them sample the per-grain rand independently: the same mean and median as above.
TEST(DamageInitialGrains, EachGrainDrawsTheThesisDistribution) {
  DamageParams p;
  p.initial_max = 0.1;
  p.initial_length = 2e-3;
  const double x[3] = {0.0123, -0.0456, 0.0789};
  EXPECT_EQ(initial_damage(p, 1, x), initial_damage(p, 987654321, x));
  const int n = 20000;
  double sum = 0.0;
  int below_quarter = 0;
  for (int i = 0; i < n; ++i) {
    const double at[3] = {20e-3 * (i % 100) - 1.0, 20e-3 * (i / 100) + 0.3, -0.01};
    const double d = initial_damage(p, 0, at);
    ASSERT_GE(d, 0.0);
    ASSERT_LT(d, 0.1);
    sum += d;
    if (d < 0.025) ++below_quarter;
  }
  EXPECT_NEAR(sum / n, 0.1 / 3.0, 5.0 * 0.1 * std::sqrt(4.0 / 45.0) / std::sqrt(double(n)));
  EXPECT_NEAR(double(below_quarter) / n, 0.5, 5.0 * 0.5 / std::sqrt(double(n)));
}

// One seed per lattice cell of edge l: a cube of edge 12 l holds 1728 seeds, so a fine sampling of
// it meets at least those grains whose seeds are inside (nearly all of them: a grain's part inside is
// missed only when it is thinner than the sampling step) and at most those of the 14^3 = 2744 cells
// that reach it (measured 2343). A grain size of l/2 or 2 l would give about 8 times more or fewer.
TEST(DamageInitialGrains, GrainsHaveTheGivenSize) {
  DamageParams p;
  p.initial_max = 0.1;
  p.initial_length = 1e-3;
  std::set<double> grains;
  const int n = 96;  // 8 samples per grain size
  for (int i = 0; i < n; ++i)
    for (int j = 0; j < n; ++j)
      for (int k = 0; k < n; ++k) {
        const double x[3] = {0.3e-3 + 12e-3 * (i + 0.5) / n, -5e-3 + 12e-3 * (j + 0.5) / n, 7e-3 + 12e-3 * (k + 0.5) / n};
        grains.insert(initial_damage(p, 0, x));
      }
  EXPECT_GT(grains.size(), 1600u);
  EXPECT_LT(grains.size(), 2744u);
}

// The point of a grain size: the weak spots stay where they are when the spacing changes. Two
// lattices of a 40 mm cube, spacing 1 mm and 0.5 mm: each coarse point's nearest fine point (0.43 mm
// away) has the very same D0 in most cases with 5 mm grains (it is in another grain only near a grain
// boundary: measured 88 %); with one rand per point (the thesis's D0) the two lattices share nothing.
TEST(DamageInitialGrains, SameWeakSpotsAtAnySpacing) {
  const auto matching_fraction = [](const DamageParams& p) {
    int same = 0, total = 0;
    for (int i = 0; i < 40; ++i)
      for (int j = 0; j < 40; ++j)
        for (int k = 0; k < 40; ++k) {
          const std::uint64_t coarse_id = 1600u * i + 40u * j + k;
          const std::uint64_t fine_id = 64000u + 6400u * (2 * i) + 80u * (2 * j) + 2 * k;
          const double coarse[3] = {1e-3 * (i + 0.5), 1e-3 * (j + 0.5), 1e-3 * (k + 0.5)};
          const double fine[3] = {0.5e-3 * (2 * i + 0.5), 0.5e-3 * (2 * j + 0.5), 0.5e-3 * (2 * k + 0.5)};
          same += initial_damage(p, coarse_id, coarse) == initial_damage(p, fine_id, fine);
          ++total;
        }
    return double(same) / total;
  };
  DamageParams per_point;
  per_point.initial_max = 0.1;
  EXPECT_LT(matching_fraction(per_point), 1e-3);
  DamageParams grains = per_point;
  grains.initial_length = 5e-3;
  EXPECT_GT(matching_fraction(grains), 0.75);
}

}  // namespace
