// An elastic wave through a column of elements (lumped mass, force pass, leapfrog around it): the end
// z = 0 is driven into the column at v0 with the sides held (uniaxial strain). Behind the front the
// stress is the acoustic one, sigma_zz = -rho0 c v0 with c = sqrt((K + 4G/3) / rho0), and the front
// has travelled c t.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/element_setup.hpp"

namespace {

TEST(FemWave, DrivenColumnCarriesAcousticStressAtSoundSpeed) {
  constexpr int kElements = 80;
  constexpr double h = 1e-3, v0 = 10.0, K = 160e9, G = 80e9, rho0 = 7850.0;
  std::vector<double> x;
  std::vector<std::int64_t> conn;
  for (int k = 0; k <= kElements; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 2; ++i) x.insert(x.end(), {i * h, j * h, k * h});
  for (int k = 0; k < kElements; ++k) {
    const std::int64_t b = 4 * k, t = 4 * (k + 1);  // node rows of the bottom and top faces
    conn.insert(conn.end(), {b, b + 1, b + 3, b + 2, t, t + 1, t + 3, t + 2});
  }
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid(K, G)};
  hvi::fem::ElementSet el = hvi::test::element_set(conn, x, steel);
  const std::size_t nodes = x.size() / 3;
  std::vector<double> mass(nodes, 0.0), v(3 * nodes, 0.0), f(3 * nodes, 0.0);
  hvi::fem::calc_lumped_mass_for_nodes(el, mass);
  for (int n = 0; n < 4; ++n) v[3 * n + 2] = v0;  // the driven end

  hvi::fem::ElementForceInput in;
  in.node_position = x;
  in.node_velocity = v;
  in.materials = steel;
  in.first = 0;
  in.last = el.n_owned;
  const double c = std::sqrt((K + 4.0 * G / 3.0) / rho0);
  const double dt = 0.5 * hvi::fem::calc_forces_for_elements(in, el, f).min_time_step;
  const double end_time = 0.6 * kElements * h / c;  // the front 60 % down the column
  double t = 0.0;
  while (t < end_time) {
    for (std::size_t n = 4; n < nodes; ++n) v[3 * n + 2] += dt * f[3 * n + 2] / mass[n];  // sides held: z only
    for (std::size_t i = 0; i < 3 * nodes; ++i) x[i] += dt * v[i];
    t += dt;
    std::fill(f.begin(), f.end(), 0.0);
    in.dt = dt;
    in.time = t;
    hvi::fem::calc_forces_for_elements(in, el, f);
  }
  const auto p = el.f64(el.col.pressure), s = el.f64(el.col.stress_dev);
  auto sigma_zz = [&](int e) { return s[6 * e + 2] - p[e]; };
  // Well behind the front (elements 10-35; the front is at 0.6 * 80 = 48): the acoustic stress.
  const double acoustic = -rho0 * c * v0;
  double mean = 0.0;
  for (int e = 10; e < 36; ++e) mean += sigma_zz(e) / 26.0;
  EXPECT_NEAR(mean, acoustic, 0.003 * std::abs(acoustic));  // measured +0.07 %
  // The front: where the stress crosses half the acoustic value, at c t within one element.
  int front = 0;
  while (front < kElements && sigma_zz(front) < 0.5 * acoustic) ++front;
  EXPECT_NEAR(front + 0.5, c * t / h, 1.0);  // measured 48.5 against 48.4
  EXPECT_NEAR(sigma_zz(kElements - 1), 0.0, 1e-6 * std::abs(acoustic));  // ahead of the front: at rest
}

}  // namespace
