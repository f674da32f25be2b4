// The assumed-strain hexahedron (assumed_strain_hex.cpp): exact for linear fields at all 8 points,
// the B-bar element itself on a parallelepiped (where the centre Jacobian is every point's), each
// hourglass mode resisted by the material with the stiffness of a hand calculation and no volumetric
// locking, and no inversion at a Gauss point of an element whose volume is still positive.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem_one_pass.hpp"
#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/hex_hourglass.hpp"

namespace {

using hvi::deck::ElementKind;
using hvi::fem::ElementFormulation;
using hvi::test::one_pass;
using hvi::test::Pass;

Pass assumed_strain_pass(const std::vector<std::int64_t>& conn, const std::vector<double>& mid,
                         const std::vector<double>& v, double dt, const hvi::material::MaterialModel& material,
                         double bulk_linear = 0.0, double bulk_quadratic = 0.0) {
  return one_pass(ElementFormulation::EightPoint, conn, mid, v, dt, material, 0.0, bulk_linear, bulk_quadratic,
                  ElementKind::AssumedStrain);
}

// The patch test (fem_one_pass.hpp) with the spring on top switched on. The one-point element
// leaves 1.1e-10 of the force scale at interior nodes on this mesh (round-off in the pressure K dV/V
// of a 1e-5 volume change): this element adds nothing to it.
TEST(FemAssumedStrain, PatchTestIsExactAtEveryPoint) {
  hvi::test::expect_exact_patch(ElementFormulation::EightPoint, ElementKind::AssumedStrain, 0.1, 1.2e-10);
}

// One pass over one element at x moving with v, with no hourglass spring; its 8 points start from
// the deviators `stress` (6 per point) when given.
struct SinglePass {
  std::vector<double> force;
  hvi::fem::ElementForceResult result;
};
SinglePass single_pass(ElementKind kind, const std::vector<double>& x, const std::vector<double>& v,
                       const hvi::material::MaterialModel& material, const std::vector<double>& stress = {}) {
  const std::vector<hvi::material::MaterialModel> materials = {material};
  hvi::fem::ElementSet set = hvi::test::element_set(hvi::test::kOneHex, x, materials, ElementFormulation::EightPoint);
  auto s = set.f64(set.col.stress_dev);
  std::copy(stress.begin(), stress.end(), s.begin());
  SinglePass r{std::vector<double>(24, 0.0), {}};
  hvi::fem::ElementForceInput in;
  in.node_position = x;
  in.node_velocity = v;
  in.dt = 1e-9;
  in.materials = materials;
  in.settings.element = kind;
  in.settings.hourglass_coefficient = 0.0;
  in.first = 0;
  in.last = 1;
  r.result = hvi::fem::calc_forces_for_elements(in, set, r.force);
  return r;
}

// Forces of one element at rest whose 8 points hold the deviators `stress`.
std::vector<double> forces_of_stress(ElementKind kind, const std::vector<double>& x,
                                     const std::vector<double>& stress) {
  const SinglePass r = single_pass(kind, x, std::vector<double>(24, 0.0), hvi::test::elastic_solid(), stress);
  EXPECT_EQ(r.result.newly_eroded, 0u);
  return r.force;
}

// On a parallelepiped the Jacobian is the same at every point, so the expansion about the centre is
// exact and the element is the B-bar element: the same point stresses for a rough velocity field with
// every hourglass mode in it (elastic, and plastic past yield), and the same nodal forces for any 8
// point deviators.
TEST(FemAssumedStrain, EqualsBBarOnAParallelepiped) {
  const double F[3][3] = {{1.3e-3, 0.2e-3, -0.1e-3}, {0.15e-3, 0.9e-3, 0.3e-3}, {-0.2e-3, 0.1e-3, 1.1e-3}};
  std::vector<double> mid(24), v(24);
  for (int I = 0; I < 8; ++I) {
    const double xi[3] = {0.5 * (1 + hvi::fem::kHexXi[I]), 0.5 * (1 + hvi::fem::kHexEta[I]),
                          0.5 * (1 + hvi::fem::kHexZeta[I])};
    for (int i = 0; i < 3; ++i) {
      mid[3 * I + i] = F[i][0] * xi[0] + F[i][1] * xi[1] + F[i][2] * xi[2];
      v[3 * I + i] = 200.0 * hvi::test::hash_unit(I, i);
    }
  }
  for (const hvi::material::MaterialModel& m : {hvi::test::elastic_solid(), hvi::test::plastic_steel()}) {
    const double dt = 2e-8;  // 200 m/s over 1 mm for 20 ns: strains of 4e-3, past the steel's yield
    const Pass as = assumed_strain_pass(hvi::test::kOneHex, mid, v, dt, m);
    const Pass bbar = one_pass(ElementFormulation::EightPoint, hvi::test::kOneHex, mid, v, dt, m, 0.0, 0.0, 0.0);
    const auto s_as = as.elements.f64(as.elements.col.stress_dev);
    const auto s_bbar = bbar.elements.f64(bbar.elements.col.stress_dev);
    double largest = 0.0;
    for (double x : s_bbar) largest = std::max(largest, std::abs(x));
    EXPECT_GT(largest, 1e7);
    for (int k = 0; k < 48; ++k) EXPECT_NEAR(s_as[k], s_bbar[k], 1e-12 * largest) << k;
    const auto ep_as = as.elements.f64(as.elements.col.plastic_strain);
    const auto ep_bbar = bbar.elements.f64(bbar.elements.col.plastic_strain);
    for (int g = 0; g < 8; ++g) EXPECT_NEAR(ep_as[g], ep_bbar[g], 1e-12) << g;
    if (m.strength.kind != hvi::deck::StrengthKind::Elastic) {
      EXPECT_GT(*std::max_element(ep_as.begin(), ep_as.end()), 1e-4);
    }
  }
  std::vector<double> stress(48);
  for (int k = 0; k < 48; ++k) stress[k] = 1e8 * hvi::test::hash_unit(k, 3);
  for (int g = 0; g < 8; ++g) stress[6 * g + 2] = -stress[6 * g] - stress[6 * g + 1];  // deviators
  const std::vector<double> f_as = forces_of_stress(ElementKind::AssumedStrain, mid, stress);
  const std::vector<double> f_bbar = forces_of_stress(ElementKind::BBar, mid, stress);
  double largest = 0.0;
  for (double f : f_bbar) largest = std::max(largest, std::abs(f));
  EXPECT_GT(largest, 10.0);
  for (int k = 0; k < 24; ++k) EXPECT_NEAR(f_as[k], f_bbar[k], 1e-12 * largest) << k;
}

// Hand calculation on a unit cube (h = 1, unit mode amplitude, so the gradients are 2 grad_xi h,
// with xi, eta, zeta = +-1/sqrt(3) at the points): v_x = xi eta gives D_xx = 2 eta, D_xy = xi, so
// dev D : D = (2/3) 4 eta^2 + 2 xi^2 = 14/9 and -f . v = 2 G dt (14/9) V = 28/9 G dt (v_y alike);
// v_z = xi eta is pure shear, D_zx = eta, D_zy = xi: 2 (1/3 + 1/3) = 4/3, -f . v = 24/9 G dt;
// v_i = xi eta zeta gives, for each axis, one axial 2 eta zeta and two shears: (2/3)(4/9) + 2/9 + 2/9
// = 20/27, -f . v = 40/27 G dt. Only the shear modulus enters (every point takes the element's
// dilatation): the same for K = 2 G and K = 5000 G.
TEST(FemAssumedStrain, HourglassModesAreResistedByTheShearModulusWithoutLocking) {
  const double G = 80e9, dt = 1e-9;
  const std::vector<double> mid = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  const int modes[2] = {2, 3};  // xi eta, xi eta zeta
  const double expected[2][3] = {{28.0 / 9.0, 28.0 / 9.0, 24.0 / 9.0}, {40.0 / 27.0, 40.0 / 27.0, 40.0 / 27.0}};
  for (int m = 0; m < 2; ++m)
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> v(24, 0.0);
      for (int I = 0; I < 8; ++I) v[3 * I + axis] = hvi::fem::kHourglassBase[modes[m]][I];
      for (double K : {2.0 * G, 5000.0 * G}) {
        const Pass r = assumed_strain_pass(hvi::test::kOneHex, mid, v, dt, hvi::test::elastic_solid(K, G));
        const double hand = expected[m][axis] * G * dt;
        EXPECT_NEAR(-r.power(), hand, 1e-9 * hand) << "mode " << modes[m] << " axis " << axis << " K/G " << K / G;
      }
    }
  // Every one of the 12 patterns is resisted on a distorted element too.
  const std::vector<double> distorted = hvi::test::as_positions(hvi::test::distorted_hex(0.2, 5));
  for (int alpha = 0; alpha < 4; ++alpha)
    for (int axis = 0; axis < 3; ++axis) {
      std::vector<double> v(24, 0.0);
      for (int I = 0; I < 8; ++I) v[3 * I + axis] = hvi::fem::kHourglassBase[alpha][I];
      const Pass r = assumed_strain_pass(hvi::test::kOneHex, distorted, v, dt, hvi::test::elastic_solid());
      EXPECT_LT(r.power(), -1e-3 * G * dt) << "mode " << alpha << " axis " << axis;
    }
}

// A unit cube whose corner node 6 is pushed in along the diagonal to (0.35, 0.35, 0.35): the volume
// is positive but the Jacobian at the Gauss point next to node 6 is not. The B-bar element inverts
// there (and would erode); the assumed-strain element never evaluates that Jacobian and goes on.
TEST(FemAssumedStrain, DoesNotInvertAtAGaussPointOfAnElementOfPositiveVolume) {
  hvi::fem::HexVectors c = hvi::test::distorted_hex(0.0);  // the unit cube
  c.x[6] = c.y[6] = c.z[6] = 0.35;
  hvi::fem::HexVectors B, grad;
  hvi::fem::calc_volume_gradient(c, B);
  ASSERT_GT(hvi::fem::hex_volume(c, B), 0.0);
  const double a = hvi::fem::kGaussAbscissa;
  ASSERT_LE(hvi::fem::shape_gradient_at(c, a, a, a, grad), 0.0);

  const std::vector<double> mid = hvi::test::as_positions(c);
  std::vector<double> v(24);
  for (int k = 0; k < 24; ++k) v[k] = 10.0 * hvi::test::hash_unit(k, 7);
  for (ElementKind kind : {ElementKind::BBar, ElementKind::AssumedStrain}) {
    const SinglePass r = single_pass(kind, mid, v, hvi::test::plastic_steel());
    EXPECT_EQ(r.result.newly_eroded, kind == ElementKind::BBar ? 1u : 0u);
    if (kind == ElementKind::AssumedStrain) {
      double sum = 0.0;
      for (double f : r.force) sum += std::abs(f);
      EXPECT_TRUE(std::isfinite(sum));
      EXPECT_GT(sum, 0.0);
      EXPECT_TRUE(std::isfinite(r.result.min_time_step));
    }
  }
}

}  // namespace
