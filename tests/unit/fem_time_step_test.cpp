// Critical time step and bulk viscosity (bulk_viscosity.hpp, thesis 3.2.16-17) through the force
// pass on a cube of elastic steel with edge h: L_e = h; at rest dt = h / c with c = sqrt((K + 4G/3)/rho0);
// in compression dt = h / (Q + sqrt(Q^2 + c^2)), Q = Q1 c + Q2 h |tr D|, and q = rho h (Q2 h trD^2 - Q1 c trD)
// pushes the compressed face back; in expansion there is neither q nor Q.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/bulk_viscosity.hpp"
#include "hvi/fem/element_forces.hpp"

namespace {

constexpr double kH = 0.01, kK = 160e9, kShear = 80e9, kRho0 = 7850.0;

struct CubeStep {
  hvi::fem::ElementForceResult pass;
  double q;
  double face_force;  // sum of f_x on the x = h face
};

// One pass with dt = 0 (state unchanged) and the x = h face moving at velocity u along x.
CubeStep cube_step(double u) {
  std::vector<double> x(24), v(24, 0.0);
  for (int I = 0; I < 8; ++I) {
    x[3 * I] = 0.5 * kH * (hvi::fem::kHexXi[I] + 1.0);
    x[3 * I + 1] = 0.5 * kH * (hvi::fem::kHexEta[I] + 1.0);
    x[3 * I + 2] = 0.5 * kH * (hvi::fem::kHexZeta[I] + 1.0);
    if (hvi::fem::kHexXi[I] > 0) v[3 * I] = u;
  }
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid(kK, kShear)};
  hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x, steel);
  hvi::fem::ElementForceInput in;
  in.node_position = x;
  in.node_velocity = v;
  in.dt = 0.0;
  in.materials = steel;
  in.settings.bulk_linear = 0.06;
  in.settings.bulk_quadratic = 1.5;
  in.first = 0;
  in.last = 1;
  std::vector<double> f(24, 0.0);
  CubeStep r;
  r.pass = hvi::fem::calc_forces_for_elements(in, el, f);
  r.q = el.f64(el.col.bulk_viscosity)[0];
  r.face_force = 0.0;
  for (int I = 0; I < 8; ++I)
    if (hvi::fem::kHexXi[I] > 0) r.face_force += f[3 * I];
  return r;
}

const double kC = std::sqrt((kK + 4.0 * kShear / 3.0) / kRho0);

TEST(FemTimeStep, ElementAtRestHasLengthOverSoundSpeed) {
  const CubeStep r = cube_step(0.0);
  EXPECT_NEAR(r.pass.min_time_step, kH / kC, 1e-14 * kH / kC);
  EXPECT_EQ(r.pass.min_time_step_element, 0);
  EXPECT_EQ(r.q, 0.0);
}

TEST(FemTimeStep, CompressionAddsBulkViscosityToTimeStepAndForce) {
  const double u = -100.0, trace = u / kH;  // -1e4 1/s
  const CubeStep r = cube_step(u);
  const double Q = 0.06 * kC + 1.5 * kH * std::abs(trace);
  const double expected_dt = kH / (Q + std::sqrt(Q * Q + kC * kC));
  EXPECT_NEAR(r.pass.min_time_step, expected_dt, 1e-13 * expected_dt);
  EXPECT_LT(r.pass.min_time_step, 0.93 * kH / kC);  // Q ~ 500 m/s against c ~ 5.8 km/s: 8 % shorter
  const double q = kRho0 * kH * (1.5 * kH * trace * trace - 0.06 * kC * trace);
  EXPECT_NEAR(r.q, q, 1e-12 * q);
  // dt = 0: no stress yet, sigma = -q I; the face x = h (area h^2) is pushed out by q h^2.
  EXPECT_NEAR(r.face_force, q * kH * kH, 1e-10 * q * kH * kH);
}

TEST(FemTimeStep, ExpansionHasNoBulkViscosity) {
  const CubeStep r = cube_step(+100.0);
  EXPECT_NEAR(r.pass.min_time_step, kH / kC, 1e-14 * kH / kC);
  EXPECT_EQ(r.q, 0.0);
  EXPECT_EQ(hvi::fem::bulk_viscosity(0.06, 1.5, kRho0, kC, kH, 1e4), 0.0);
}

}  // namespace
