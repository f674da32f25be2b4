// A single element in uniaxial strain through the force pass and the shared material update: the
// face x = h moves at constant velocity -u, the others are held (v_x = -u x / h, a linear field).
// Small strain: sigma_xx = (lambda + 2 mu) eps, sigma_yy = sigma_zz = lambda eps (Hooke). Larger
// strain: the internal energy gained equals the work done on the element by its nodes.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"

namespace {

constexpr double kH = 0.01, kK = 160e9, kShear = 80e9;

struct Compression {
  hvi::fem::ElementSet elements;
  double work = 0.0;  // done on the element by its nodes: -sum (f^{n-1} + f^n)/2 . (x^n - x^{n-1})
};

Compression compress(hvi::fem::ElementFormulation formulation, double speed, double dt, int steps,
                     double bulk_linear, double bulk_quadratic) {
  std::vector<double> x(24), v(24, 0.0);
  for (int I = 0; I < 8; ++I) {
    x[3 * I] = 0.5 * kH * (hvi::fem::kHexXi[I] + 1.0);
    x[3 * I + 1] = 0.5 * kH * (hvi::fem::kHexEta[I] + 1.0);
    x[3 * I + 2] = 0.5 * kH * (hvi::fem::kHexZeta[I] + 1.0);
    if (hvi::fem::kHexXi[I] > 0) v[3 * I] = -speed;
  }
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid(kK, kShear)};
  Compression c{hvi::test::element_set(hvi::test::kOneHex, x, steel, formulation)};
  hvi::fem::ElementForceInput in;
  in.node_velocity = v;
  in.materials = steel;
  in.settings.bulk_linear = bulk_linear;
  in.settings.bulk_quadratic = bulk_quadratic;
  in.first = 0;
  in.last = 1;
  std::vector<double> f_old(24, 0.0), f(24, 0.0);
  in.node_position = x;
  in.dt = 0.0;
  hvi::fem::calc_forces_for_elements(in, c.elements, f_old);  // forces at t = 0 (q of the initial velocity)
  for (int n = 1; n <= steps; ++n) {
    for (int k = 0; k < 24; ++k) x[k] += dt * v[k];
    in.dt = dt;
    in.time = n * dt;
    std::fill(f.begin(), f.end(), 0.0);
    hvi::fem::calc_forces_for_elements(in, c.elements, f);
    for (int k = 0; k < 24; ++k) c.work -= 0.5 * (f_old[k] + f[k]) * dt * v[k];
    f_old = f;
  }
  return c;
}

void expect_hooke(const hvi::fem::ElementSet& el, double eps, int point) {
  const double p = el.f64(el.col.pressure)[point];
  const double* s = &el.f64(el.col.stress_dev)[6 * point];
  const double sxx = s[0] - p, syy = s[1] - p, szz = s[2] - p;
  const double lambda = kK - 2.0 * kShear / 3.0;
  const double expected_xx = (lambda + 2.0 * kShear) * eps, expected_yy = lambda * eps;
  EXPECT_NEAR(sxx, expected_xx, 1e-6 * std::abs(expected_xx)) << "point " << point;
  EXPECT_NEAR(syy, expected_yy, 1e-6 * std::abs(expected_yy)) << "point " << point;
  EXPECT_NEAR(szz, expected_yy, 1e-6 * std::abs(expected_yy)) << "point " << point;
  EXPECT_NEAR(s[3], 0.0, 1e-9 * std::abs(expected_xx));
}

// eps = -1e-7 in 10 steps (bulk viscosity off: it is not part of the material's stress).
TEST(FemUniaxialStrain, SmallStrainFollowsHooke) {
  const double speed = 1.0, dt = 1e-10;  // 1e-10 m per step
  const int steps = 10;
  const double eps = -speed * dt * steps / kH;
  const Compression c = compress(hvi::fem::ElementFormulation::OnePoint, speed, dt, steps, 0.0, 0.0);
  expect_hooke(c.elements, eps, 0);
}

TEST(FemUniaxialStrain, BBarSmallStrainFollowsHookeAtEveryPoint) {
  const double speed = 1.0, dt = 1e-10;
  const int steps = 10;
  const Compression c = compress(hvi::fem::ElementFormulation::EightPoint, speed, dt, steps, 0.0, 0.0);
  for (int g = 0; g < 8; ++g) expect_hooke(c.elements, -speed * dt * steps / kH, g);
}

// eps = -2e-3 in 200 steps at 100 m/s with the default bulk viscosity: the energy m (e - e0), which
// holds the elastic energy and the bulk-viscosity heating, equals the work of the nodal forces.
TEST(FemUniaxialStrain, InternalEnergyEqualsWorkOfNodalForces) {
  const double speed = 100.0, dt = 1e-9;
  const int steps = 200;
  for (auto formulation : {hvi::fem::ElementFormulation::OnePoint, hvi::fem::ElementFormulation::EightPoint}) {
    const Compression c = compress(formulation, speed, dt, steps, 0.06, 1.5);
    const hvi::fem::ElementSet& el = c.elements;
    const double mass = el.f64(el.col.mass)[0];
    double energy = 0.0;
    for (int g = 0; g < el.points(); ++g) energy += mass / el.points() * el.f64(el.col.internal_energy)[g];
    const double lambda_2mu = kK + 4.0 * kShear / 3.0, eps = speed * dt * steps / kH;
    const double elastic = 0.5 * lambda_2mu * eps * eps * kH * kH * kH;
    EXPECT_GT(energy, 1.05 * elastic);  // the bulk viscosity heats too (about 20 % here)
    EXPECT_NEAR(energy, c.work, 1e-9 * c.work) << "points " << el.points();
  }
}

}  // namespace
