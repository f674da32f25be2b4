// The B-bar (mean dilatation) hexahedron (bbar_hex.cpp): exact for linear fields at all 8 Gauss
// points, the same stress and forces as the one-point element for a homogeneous deformation, and
// no volumetric locking: an isochoric bending mode is resisted by the shear modulus alone, whatever
// the bulk modulus, and every hourglass mode is resisted without hourglass control.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem_one_pass.hpp"
#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/hex_hourglass.hpp"

namespace {

using hvi::fem::ElementFormulation;
using hvi::test::linear_velocity;
using hvi::test::one_pass;
using hvi::test::Pass;

// Linear field on a distorted 3^3 patch: all 8 points of every element exact (fem_one_pass.hpp).
TEST(FemBBar, PatchTestIsExactAtEveryGaussPoint) {
  hvi::test::expect_exact_patch(ElementFormulation::EightPoint, hvi::deck::ElementKind::BBar, 0.0, 1e-10);
}

// Homogeneous deformation of one distorted element, bulk viscosity on: B-bar and one-point give the
// same nodal forces (the hourglass control of the one-point element sees nothing).
TEST(FemBBar, HomogeneousDeformationMatchesOnePoint) {
  const std::vector<double> mid = hvi::test::as_positions(hvi::test::distorted_hex(0.2, 4));
  const std::vector<double> v = linear_velocity(mid, 100.0);
  const hvi::material::MaterialModel steel = hvi::test::elastic_solid();
  const Pass bbar = one_pass(ElementFormulation::EightPoint, hvi::test::kOneHex, mid, v, 1e-7, steel, 0.0, 0.06, 1.5);
  const Pass one = one_pass(ElementFormulation::OnePoint, hvi::test::kOneHex, mid, v, 1e-7, steel, 0.1, 0.06, 1.5);
  double largest = 0.0, sum[3] = {0, 0, 0};
  for (double f : one.force) largest = std::max(largest, std::abs(f));
  EXPECT_GT(largest, 1e3);
  for (int k = 0; k < 24; ++k) {
    EXPECT_NEAR(bbar.force[k], one.force[k], 1e-10 * largest) << k;
    sum[k % 3] += bbar.force[k];
  }
  for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-12 * largest);
  EXPECT_DOUBLE_EQ(bbar.elements.f64(bbar.elements.col.density)[7], one.elements.f64(one.elements.col.density)[0]);
}

// The isochoric bending mode v_x = A xi eta on a unit cube (A = 1 m/s): tr D = 2 A eta (nonzero at
// each Gauss point, zero on average), so a plain 2x2x2 element would store the volumetric power
// K tr D^2 V = K a^2 V / 3 (a = 2A/h) and lock as K -> infinity. With the mean dilatation the volume
// does not change (p = 0) and the power is the deviatoric one only: s : D = 2 G dt dev D : dev D with
// dev D : dev D = (2/3) a^2 eta^2 + a^2 xi^2 / 2 = 7 a^2 / 18 at the Gauss points, so
//   -f . v = 7 G dt a^2 V / 9 = 28/9 G dt,
// the same for K = 2 G (nu = 0.29) and K = 5000 G (nu = 0.4999). The one-point element does not see
// the mode at all (no hourglass control: zero power).
TEST(FemBBar, BendingModeIsResistedByShearOnlyWithoutLocking) {
  const double G = 80e9, dt = 1e-9;
  const std::vector<double> mid = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  std::vector<double> v(24, 0.0);
  for (int I = 0; I < 8; ++I) v[3 * I] = hvi::fem::kHourglassBase[2][I];  // xi eta
  for (double K : {2.0 * G, 5000.0 * G}) {
    const Pass r = one_pass(ElementFormulation::EightPoint, hvi::test::kOneHex, mid, v, dt,
                            hvi::test::elastic_solid(K, G), 0.0, 0.0, 0.0);
    EXPECT_NEAR(-r.power(), 28.0 / 9.0 * G * dt, 1e-6 * 28.0 / 9.0 * G * dt) << "K/G " << K / G;
    EXPECT_NEAR(r.elements.f64(r.elements.col.density)[0], 7850.0, 1e-12 * 7850.0);
  }
  const Pass one = one_pass(ElementFormulation::OnePoint, hvi::test::kOneHex, mid, v, dt,
                            hvi::test::elastic_solid(2.0 * G, G), 0.0, 0.0, 0.0);
  EXPECT_NEAR(one.power(), 0.0, 1e-9 * G * dt);
}

// Full integration leaves no zero-energy mode: each of the 12 hourglass modes does negative work.
TEST(FemBBar, EveryHourglassModeIsResistedWithoutHourglassControl) {
  const std::vector<double> mid = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  for (int alpha = 0; alpha < 4; ++alpha)
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> v(24, 0.0);
      for (int I = 0; I < 8; ++I) v[3 * I + axis] = hvi::fem::kHourglassBase[alpha][I];
      const Pass r = one_pass(ElementFormulation::EightPoint, hvi::test::kOneHex, mid, v, 1e-9,
                              hvi::test::elastic_solid(), 0.0, 0.0, 0.0);
      EXPECT_LT(r.power(), -1e-3 * 80e9 * 1e-9) << "mode " << alpha << " axis " << axis;
    }
}

// A model with B-bar and one-point bodies keeps all its elements in one set of 8 points per element
// (ElementFormulation::EightPoint storage, ElementForceInput::body_settings): each element then steps exactly as
// it would in a set of its own formulation. Two distorted elements, body 0 one-point with stiffness
// hourglass control, body 1 B-bar, plastic steel, 20 steps of a velocity with hourglass and shear
// parts: the same forces and states bit for bit, and the one-point element's 8 points all hold its one.
TEST(FemBBar, MixedSetStepsEachElementAsItsOwnFormulation) {
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::plastic_steel()};
  std::vector<double> x0;
  for (int b = 0; b < 2; ++b) {
    const std::vector<double> c = hvi::test::as_positions(hvi::test::distorted_hex(0.15, 3 + b));
    for (int k = 0; k < 24; ++k) x0.push_back(1e-3 * c[k] + (k % 3 == 0 ? 2e-3 * b : 0.0));
  }
  std::vector<std::int64_t> conn(16);
  for (int k = 0; k < 16; ++k) conn[k] = k;
  auto velocity = [](double t, std::size_t n, int c) {
    return 300.0 * hvi::test::hash_unit(n, c) * std::sin(2e7 * t + c) + (c == 0 ? 30.0 * std::cos(3e7 * t) : 0.0);
  };
  struct Run {
    hvi::fem::ElementSet set;
    std::vector<std::int64_t> conn;
    std::vector<double> x, force;
    std::vector<hvi::deck::FemSettings> body_settings;
  };
  hvi::deck::FemSettings settings;
  settings.hourglass = hvi::deck::HourglassKind::Stiffness;
  settings.hourglass_coefficient = 0.05;
  hvi::deck::FemSettings bbar_settings = settings;
  bbar_settings.element = hvi::deck::ElementKind::BBar;
  auto make = [&](ElementFormulation f, std::size_t first_node, std::size_t nodes,
                  std::vector<hvi::deck::FemSettings> body_settings, int body) {
    Run r{hvi::fem::ElementSet(f), {}, {}, {}, std::move(body_settings)};
    r.x.assign(x0.begin() + 3 * first_node, x0.begin() + 3 * (first_node + nodes));
    for (std::size_t k = 0; k < 8 * (nodes / 8); ++k) r.conn.push_back(static_cast<std::int64_t>(k));
    r.set = hvi::test::element_set(r.conn, r.x, steel, f);
    auto body_column = r.set.i32(r.set.col.body);
    for (std::size_t e = 0; e < body_column.size(); ++e) body_column[e] = body < 0 ? static_cast<int>(e) : body;
    return r;
  };
  Run mixed = make(ElementFormulation::EightPoint, 0, 16, {settings, bbar_settings}, -1);
  Run one = make(ElementFormulation::OnePoint, 0, 8, {}, 0);
  Run full = make(ElementFormulation::EightPoint, 8, 8, {}, 1);
  const double dt = 2e-9;
  for (int step = 0; step <= 20; ++step)
    for (Run* r : {&mixed, &one, &full}) {
      const std::size_t offset = r == &full ? 8 : 0;
      std::vector<double> v(r->x.size());
      for (std::size_t k = 0; k < v.size(); ++k) v[k] = velocity(step * dt, k / 3 + offset, static_cast<int>(k % 3));
      if (step > 0)
        for (std::size_t k = 0; k < v.size(); ++k) r->x[k] += dt * v[k];
      hvi::fem::ElementForceInput in;
      in.node_position = r->x;
      in.node_velocity = v;
      in.dt = step > 0 ? dt : 0.0;
      in.time = step * dt;
      in.materials = steel;
      in.settings = settings;
      in.body_settings = r->body_settings;
      in.first = 0;
      in.last = r->set.n_owned;
      r->force.assign(r->x.size(), 0.0);
      hvi::fem::calc_forces_for_elements(in, r->set, r->force);
    }
  for (int k = 0; k < 24; ++k) {
    EXPECT_EQ(mixed.force[k], one.force[k]) << k;
    EXPECT_EQ(mixed.force[24 + k], full.force[k]) << k;
  }
  EXPECT_NE(one.force, std::vector<double>(one.force.size(), 0.0));
  const auto ep = mixed.set.f64(mixed.set.col.plastic_strain), s = mixed.set.f64(mixed.set.col.stress_dev);
  const double ep_one = one.set.f64(one.set.col.plastic_strain)[0];
  EXPECT_GT(ep_one, 0.0);  // the step reached the plastic range
  for (int g = 0; g < 8; ++g) {
    EXPECT_EQ(ep[g], ep_one) << g;
    EXPECT_EQ(ep[8 + g], full.set.f64(full.set.col.plastic_strain)[g]) << g;
    for (int c = 0; c < 6; ++c) EXPECT_EQ(s[6 * g + c], one.set.f64(one.set.col.stress_dev)[c]);
  }
  for (int k = 0; k < 12; ++k)
    EXPECT_EQ(mixed.set.f64(mixed.set.col.hourglass_stress)[k], one.set.f64(one.set.col.hourglass_stress)[k]);
}

}  // namespace
