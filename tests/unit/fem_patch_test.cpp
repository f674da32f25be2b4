// Patch tests of the one-point hexahedron (hex_kinematics.hpp, hex_hourglass.hpp, element_forces.hpp):
// a linear velocity field on distorted elements gives exactly its constant gradient and no hourglass
// rate; a uniform stress gives forces that sum to zero on each element and cancel at interior nodes.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/hex_hourglass.hpp"
#include "hvi/fem/hex_kinematics.hpp"

namespace {

using hvi::fem::HexVectors;

// An arbitrary (non-symmetric) velocity gradient and a translation velocity.
constexpr double kG[9] = {0.3, -1.1, 0.7, 0.4, -0.9, 0.25, -0.6, 0.8, 0.5};
constexpr double kV0[3] = {2.0, -1.0, 0.5};

void linear_velocity(const double* x, double* v) {
  for (int i = 0; i < 3; ++i) v[i] = kV0[i] + kG[3 * i] * x[0] + kG[3 * i + 1] * x[1] + kG[3 * i + 2] * x[2];
}

HexVectors linear_velocity_on(const HexVectors& c) {
  HexVectors v;
  for (int I = 0; I < 8; ++I) {
    const double x[3] = {c.x[I], c.y[I], c.z[I]};
    double u[3];
    linear_velocity(x, u);
    v.x[I] = u[0];
    v.y[I] = u[1];
    v.z[I] = u[2];
  }
  return v;
}

TEST(FemPatch, LinearVelocityGivesExactGradientAndNoHourglassRate) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    const HexVectors c = hvi::test::distorted_hex(0.2, seed);
    HexVectors B;
    hvi::fem::calc_volume_gradient(c, B);
    const double volume = hvi::fem::hex_volume(c, B);
    const HexVectors v = linear_velocity_on(c);
    double L[9];
    hvi::fem::calc_velocity_gradient(B, v, 1.0 / volume, L);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(L[k], kG[k], 1e-12) << "seed " << seed << " L" << k;

    hvi::fem::HourglassShape shape;
    hvi::fem::calc_hourglass_shape(c, B, volume, shape);
    double g[12];
    hvi::fem::calc_hourglass_rates(shape, v, g);
    for (int k = 0; k < 12; ++k) EXPECT_NEAR(g[k], 0.0, 1e-13) << "seed " << seed << " mode " << k;
  }
}

TEST(FemPatch, StressForcesOfOneElementSumToZero) {
  const HexVectors c = hvi::test::distorted_hex(0.2, 9);
  HexVectors B, f{};
  hvi::fem::calc_volume_gradient(c, B);
  const double sigma[6] = {-3.0, 1.5, 2.0, 0.7, -0.4, 1.1};
  hvi::fem::add_stress_forces(B, sigma, 1.0, f);
  double sum[3] = {0, 0, 0}, largest = 0.0;
  for (int I = 0; I < 8; ++I) {
    sum[0] += f.x[I];
    sum[1] += f.y[I];
    sum[2] += f.z[I];
    largest = std::max({largest, std::abs(f.x[I]), std::abs(f.y[I]), std::abs(f.z[I])});
  }
  EXPECT_GT(largest, 0.1);
  for (double s : sum) EXPECT_NEAR(s, 0.0, 1e-14);
}

// A 3^3 patch with distorted interior nodes: every element gets the exact gradient of a linear
// velocity field; under a uniform stress the net force on each interior node is zero (sum over the 8
// elements around it of sigma B_I), the boundary nodes carry the traction sigma n dA (checked through
// the total on the x = 1 face: sigma . e_x times its area).
TEST(FemPatch, DistortedPatchHasExactGradientAndUnloadedInteriorNodes) {
  const hvi::test::BoxMesh mesh = hvi::test::box_mesh(3, 1.0 / 3.0, 0.2);
  const double sigma[6] = {-3.0, 1.5, 2.0, 0.7, -0.4, 1.1};
  std::vector<double> force(mesh.position.size(), 0.0);
  for (std::size_t e = 0; e < mesh.elements(); ++e) {
    HexVectors c, B, f{};
    for (int I = 0; I < 8; ++I) {
      const std::size_t n = static_cast<std::size_t>(mesh.connectivity[8 * e + I]);
      c.x[I] = mesh.position[3 * n];
      c.y[I] = mesh.position[3 * n + 1];
      c.z[I] = mesh.position[3 * n + 2];
    }
    hvi::fem::calc_volume_gradient(c, B);
    double L[9];
    hvi::fem::calc_velocity_gradient(B, linear_velocity_on(c), 1.0 / hvi::fem::hex_volume(c, B), L);
    for (int k = 0; k < 9; ++k) EXPECT_NEAR(L[k], kG[k], 1e-12) << "element " << e;
    hvi::fem::add_stress_forces(B, sigma, 1.0, f);
    for (int I = 0; I < 8; ++I) {
      const std::size_t n = static_cast<std::size_t>(mesh.connectivity[8 * e + I]);
      force[3 * n] += f.x[I];
      force[3 * n + 1] += f.y[I];
      force[3 * n + 2] += f.z[I];
    }
  }
  int interior = 0;
  double face[3] = {0, 0, 0};
  for (std::size_t n = 0; n < mesh.nodes(); ++n) {
    if (mesh.interior(n)) {
      ++interior;
      for (int d = 0; d < 3; ++d) EXPECT_NEAR(force[3 * n + d], 0.0, 1e-14) << "node " << n;
    }
    if (n % 4 == 3)  // i = n: the x = 1 face
      for (int d = 0; d < 3; ++d) face[d] += force[3 * n + d];
  }
  EXPECT_EQ(interior, 8);
  // Force on the face x = 1 (outward normal e_x, area 1): -sigma e_x (the internal force pulls inward).
  EXPECT_NEAR(face[0], 3.0, 1e-13);
  EXPECT_NEAR(face[1], -1.1, 1e-13);
  EXPECT_NEAR(face[2], 0.4, 1e-13);
}

// The whole force pass on a distorted 3^3 patch in a linear velocity field (elastic steel, viscous
// hourglass control on): every element gets the same density and the deviator 2 G dt dev(D) of the
// exact D, the interior nodes no net force, and the hourglass control does no work. (The bulk
// viscosity is off: q scales with each element's own length, so it is not uniform on a distorted patch.)
TEST(FemPatch, ForcePassOnDistortedPatchIsExactForLinearField) {
  const double h = 1e-3, dt = 1e-7;
  const hvi::test::BoxMesh mesh = hvi::test::box_mesh(3, h, 0.2);
  // v linear in the mid-step positions; x^{n-1} and x^n half a step either side (affine images).
  const std::size_t nodes = mesh.nodes();
  std::vector<double> v(3 * nodes), x_old(3 * nodes), x_new(3 * nodes);
  for (std::size_t n = 0; n < nodes; ++n) {
    linear_velocity(&mesh.position[3 * n], &v[3 * n]);
    for (int d = 0; d < 3; ++d) {
      v[3 * n + d] *= 100.0;  // |D| dt ~ 1e-5
      x_old[3 * n + d] = mesh.position[3 * n + d] - 0.5 * dt * v[3 * n + d];
      x_new[3 * n + d] = mesh.position[3 * n + d] + 0.5 * dt * v[3 * n + d];
    }
  }
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};
  hvi::fem::ElementSet elements = hvi::test::element_set(mesh.connectivity, x_old, steel);
  hvi::fem::ElementForceInput in;
  in.node_position = x_new;
  in.node_velocity = v;
  in.dt = dt;
  in.materials = steel;
  in.settings.hourglass_coefficient = 0.1;
  in.settings.bulk_linear = in.settings.bulk_quadratic = 0.0;
  in.first = 0;
  in.last = elements.n_owned;
  std::vector<double> force(3 * nodes, 0.0);
  const hvi::fem::ElementForceResult result = hvi::fem::calc_forces_for_elements(in, elements, force);
  EXPECT_EQ(result.newly_eroded, 0u);

  // D = 100 sym(kG), dev(D) by hand; s = 2 G dt dev(D) (the deviator starts at zero, so no rotation term).
  const double trace = 100.0 * (kG[0] + kG[4] + kG[8]);
  const double D[6] = {100.0 * kG[0], 100.0 * kG[4], 100.0 * kG[8], 50.0 * (kG[5] + kG[7]),
                       50.0 * (kG[2] + kG[6]), 50.0 * (kG[1] + kG[3])};
  const double G = steel[0].shear_modulus;
  const auto s = elements.f64(elements.col.stress_dev);
  const auto rho = elements.f64(elements.col.density);
  for (std::size_t e = 0; e < elements.n_owned; ++e) {
    for (int k = 0; k < 6; ++k) {
      const double expected = 2.0 * G * dt * (k < 3 ? D[k] - trace / 3.0 : D[k]);
      EXPECT_NEAR(s[6 * e + k], expected, 1e-9 * std::abs(2.0 * G * dt * 100.0)) << "element " << e << " k " << k;
    }
    EXPECT_NEAR(rho[e], rho[0], 1e-12 * rho[0]);
  }
  EXPECT_LT(std::abs(rho[0] / 7850.0 - 1.0 + trace * dt), 1e-9);  // rho^n / rho^{n-1} = 1 - tr D dt + O(dt^2)
  const double scale = 2.0 * G * dt * 100.0 * h * h;  // a typical element force
  for (std::size_t n = 0; n < nodes; ++n) {
    if (!mesh.interior(n)) continue;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(force[3 * n + d], 0.0, 1e-10 * scale) << "node " << n;
  }
  EXPECT_NEAR(result.hourglass_work, 0.0, 1e-20);
}

}  // namespace
