// Energy conservation of the element pass inside a leapfrog (thesis 3.2.11): a free 4^3 patch of
// distorted elastic-steel elements, set moving with a compression plus a rough nodal velocity field
// that excites hourglass modes, for 300 steps. Kinetic energy (at whole steps, the mean of the two
// half-step values) plus internal energy (elastic + bulk-viscosity heat) plus the work done on the
// hourglass control stays at its initial value: the forces and the energy updates are consistent.
// Measured: relative errors 1.4e-5 (one point, viscous), 1.3e-5 (stiffness), 1.3e-5 (B-bar),
// 1.3e-5 (assumed strain, with and without the spring), falling as dt^2; before the hourglass work
// was made trapezoidal the viscous form was off by 6e-3 (first order), and with per-point B-bar
// energies by 5e-3.
#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/element_setup.hpp"

namespace {

double run_patch(hvi::fem::ElementFormulation formulation, hvi::deck::HourglassKind hourglass, double* hourglass_share,
                 hvi::deck::ElementKind element = hvi::deck::ElementKind::OnePoint, double coefficient = 0.1) {
  const double h = 1e-3;
  hvi::test::BoxMesh mesh = hvi::test::box_mesh(4, h, 0.2);
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};
  hvi::fem::ElementSet el = hvi::test::element_set(mesh.connectivity, mesh.position, steel, formulation);
  const std::size_t nodes = mesh.nodes();
  std::vector<double> mass(nodes, 0.0), v(3 * nodes), f(3 * nodes, 0.0);
  hvi::fem::calc_lumped_mass_for_nodes(el, mass);
  for (std::size_t n = 0; n < nodes; ++n)
    for (int d = 0; d < 3; ++d)
      v[3 * n + d] = -2e3 * (mesh.position[3 * n + d] - 2 * h) + 1.0 * hvi::test::hash_unit(n, 10 + d);

  hvi::fem::ElementForceInput in;
  in.node_position = mesh.position;
  in.node_velocity = v;
  in.materials = steel;
  in.settings.hourglass = hourglass;
  in.settings.element = element;
  in.settings.hourglass_coefficient = coefficient;
  in.first = 0;
  in.last = el.n_owned;
  // Kinetic energy at t^n: 1/2 m v^{n-1/2} . v^{n+1/2}, the leapfrog's own (for a linear system it
  // makes the total exactly conserved; the mean of the two half-step energies is off by O((w dt)^2)).
  auto kinetic = [&](const std::vector<double>& before) {
    double k = 0.0;
    for (std::size_t i = 0; i < 3 * nodes; ++i) k += 0.5 * mass[i / 3] * before[i] * v[i];
    return k;
  };
  auto internal = [&]() {
    double e = 0.0;
    const int P = el.points();
    for (std::size_t i = 0; i < el.n_owned; ++i)
      for (int g = 0; g < P; ++g) e += el.f64(el.col.mass)[i] / P * el.f64(el.col.internal_energy)[P * i + g];
    return e;
  };
  // Pass at t = 0 (dt = 0): forces f^0; then v^{1/2} = v^{-1/2} + dt f^0/m taking v^{-1/2} = v0.
  const double dt = 0.4 * hvi::fem::calc_forces_for_elements(in, el, f).min_time_step;
  double hourglass_work = 0.0, start = 0.0, worst = 0.0;
  for (int step = 0; step < 300; ++step) {
    const std::vector<double> v_before = v;
    for (std::size_t i = 0; i < 3 * nodes; ++i) v[i] += dt * f[i] / mass[i / 3];
    const double k_whole = kinetic(v_before);
    const double total = k_whole + internal() + hourglass_work;
    if (step == 0) start = total;
    worst = std::max(worst, std::abs(total - start));
    for (std::size_t i = 0; i < 3 * nodes; ++i) mesh.position[i] += dt * v[i];
    std::fill(f.begin(), f.end(), 0.0);
    in.dt = dt;
    const hvi::fem::ElementForceResult r = hvi::fem::calc_forces_for_elements(in, el, f);
    EXPECT_EQ(r.newly_eroded, 0u);
    hourglass_work += r.hourglass_work;
  }
  *hourglass_share = hourglass_work / start;
  return worst / start;
}

TEST(FemEnergy, LeapfrogConservesEnergyWithHourglassAndBulkViscosity) {
  using hvi::deck::HourglassKind;
  using hvi::fem::ElementFormulation;
  double share = 0.0;
  EXPECT_LT(run_patch(ElementFormulation::OnePoint, HourglassKind::Viscous, &share), 1e-4);
  EXPECT_GT(share, 0.01);  // the hourglass control does take energy
  EXPECT_LT(run_patch(ElementFormulation::OnePoint, HourglassKind::Stiffness, &share), 1e-4);
  EXPECT_GT(share, 0.01);
  EXPECT_LT(run_patch(ElementFormulation::EightPoint, HourglassKind::Viscous, &share), 1e-4);
  EXPECT_EQ(share, 0.0);  // no hourglass control in the B-bar element
  // The assumed-strain element: its material points resist the patterns (internal energy), and the
  // optional spring on top is hourglass work.
  using hvi::deck::ElementKind;
  const ElementFormulation eight = ElementFormulation::EightPoint;
  EXPECT_LT(run_patch(eight, HourglassKind::Stiffness, &share, ElementKind::AssumedStrain, 0.0), 1e-4);
  EXPECT_EQ(share, 0.0);
  EXPECT_LT(run_patch(eight, HourglassKind::Stiffness, &share, ElementKind::AssumedStrain, 0.1), 1e-4);
  EXPECT_GT(share, 0.001);
}

}  // namespace
