// Erosion (erosion.hpp) and lumped mass (element_setup.hpp): inverted elements are flagged without a
// NaN, eroded elements add no force and no time step, the plastic-strain, time-step and material-failure
// limits erode, and the nodal masses are eighths of the element masses.
#include <gtest/gtest.h>

#include <cmath>
#include <numeric>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/element_setup.hpp"
#include "hvi/fem/erosion.hpp"

namespace {

using hvi::fem::ElementFormulation;

hvi::fem::ElementForceInput pass_input(std::span<const double> x, std::span<const double> v, double dt,
                                       std::span<const hvi::material::MaterialModel> materials, std::size_t n) {
  hvi::fem::ElementForceInput in;
  in.node_position = x;
  in.node_velocity = v;
  in.dt = dt;
  in.materials = materials;
  in.first = 0;
  in.last = n;
  return in;
}

// The element is turned inside out over one step (its top face pushed through the bottom one): the
// pass flags it kErodedInverted, adds no force, and leaves its state as it was; nothing is NaN.
TEST(FemErosion, InvertedElementIsFlaggedWithoutNaN) {
  for (auto formulation : {ElementFormulation::OnePoint, ElementFormulation::EightPoint}) {
    const std::vector<double> x_old = hvi::test::as_positions(hvi::test::distorted_hex(0.1, 2));
    std::vector<double> x_new = x_old, v(24, 0.0);
    const double dt = 1e-6;
    for (int I = 4; I < 8; ++I) {
      x_new[3 * I + 2] -= 2.5;  // the top face ends 1.5 below the bottom one
      v[3 * I + 2] = (x_new[3 * I + 2] - x_old[3 * I + 2]) / dt;
    }
    const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x_old, steel, formulation);
    std::vector<double> f(24, 0.0);
    const auto result = hvi::fem::calc_forces_for_elements(pass_input(x_new, v, dt, steel, 1), el, f);
    EXPECT_EQ(result.newly_eroded, 1u);
    EXPECT_EQ(el.u8(el.col.eroded)[0], hvi::fem::kErodedInverted);
    EXPECT_EQ(result.min_time_step, HUGE_VAL);
    for (double fk : f) EXPECT_EQ(fk, 0.0);
    for (int g = 0; g < el.points(); ++g) {
      EXPECT_EQ(el.f64(el.col.density)[g], 7850.0);
      EXPECT_TRUE(std::isfinite(el.f64(el.col.pressure)[g]));
    }
  }
}

// One node pushed through the opposite face: the mean volume stays positive (the one-point element
// carries on), but a Gauss-point Jacobian of the B-bar element is negative and it erodes.
TEST(FemErosion, BBarFlagsNegativeJacobianThatOnePointTolerates) {
  std::vector<double> x = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  x[3 * 6 + 0] = x[3 * 6 + 1] = x[3 * 6 + 2] = 0.2;  // node 6 from (1,1,1) to near node 0
  const std::vector<double> v(24, 0.0);
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};
  for (auto formulation : {ElementFormulation::OnePoint, ElementFormulation::EightPoint}) {
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x, steel, formulation);
    std::vector<double> f(24, 0.0);
    const auto result = hvi::fem::calc_forces_for_elements(pass_input(x, v, 0.0, steel, 1), el, f);
    EXPECT_GT(el.f64(el.col.reference_volume)[0], 0.0);
    EXPECT_EQ(result.newly_eroded, formulation == ElementFormulation::EightPoint ? 1u : 0u);
  }
}

// Two elements side by side, the first eroded beforehand: the pass gives exactly the forces and
// time step of the second element alone.
TEST(FemErosion, ErodedElementAddsNoForceAndNoTimeStep) {
  // 12 nodes: elements 0 (x in [0,1]) and 1 (x in [1,2]) share the face x = 1.
  std::vector<double> x;
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 2; ++j)
      for (int i = 0; i < 3; ++i) x.insert(x.end(), {double(i), double(j), double(k)});
  auto node = [](int i, int j, int k) { return static_cast<std::int64_t>(i + 3 * j + 6 * k); };
  std::vector<std::int64_t> conn;
  for (int e = 0; e < 2; ++e)
    conn.insert(conn.end(), {node(e, 0, 0), node(e + 1, 0, 0), node(e + 1, 1, 0), node(e, 1, 0), node(e, 0, 1),
                             node(e + 1, 0, 1), node(e + 1, 1, 1), node(e, 1, 1)});
  std::vector<double> v(x.size(), 0.0);
  for (std::size_t n = 0; n < x.size() / 3; ++n) v[3 * n] = -1.0 * x[3 * n];  // compression along x
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};

  hvi::fem::ElementSet both = hvi::test::element_set(conn, x, steel);
  both.u8(both.col.eroded)[0] = hvi::fem::kErodedFailed;
  std::vector<double> f_both(x.size(), 0.0);
  const auto r_both = hvi::fem::calc_forces_for_elements(pass_input(x, v, 1e-7, steel, 2), both, f_both);

  const std::vector<std::int64_t> second(conn.begin() + 8, conn.end());
  hvi::fem::ElementSet alone = hvi::test::element_set(second, x, steel);
  std::vector<double> f_alone(x.size(), 0.0);
  const auto r_alone = hvi::fem::calc_forces_for_elements(pass_input(x, v, 1e-7, steel, 1), alone, f_alone);

  EXPECT_EQ(r_both.newly_eroded, 0u);
  EXPECT_EQ(r_both.min_time_step, r_alone.min_time_step);
  EXPECT_EQ(r_both.min_time_step_element, 1);
  for (std::size_t k = 0; k < x.size(); ++k) EXPECT_EQ(f_both[k], f_alone[k]) << k;
  for (int I = 0; I < 8; ++I) {
    if (hvi::fem::kHexXi[I] < 0) {
      EXPECT_EQ(f_both[3 * conn[I]], 0.0);  // the x = 0 face touches only element 0
    }
  }
}

// Simple shear of plastic steel, 1 % per step: past the 5 % plastic-strain limit the element erodes;
// a time-step limit above the element's dt erodes at once; spall (p below -1 MPa in expansion) fails
// the material and erodes it.
TEST(FemErosion, LimitsAndMaterialFailureErode) {
  const std::vector<double> x0 = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  std::vector<double> shear(24, 0.0), expand(24, 0.0);
  for (int I = 0; I < 8; ++I) {
    shear[3 * I] = 1e4 * x0[3 * I + 1];  // v_x = 1e4 y: shear rate 1e4 1/s, 1e-2 per 1e-6 s step
    for (int d = 0; d < 3; ++d) expand[3 * I + d] = 1e3 * x0[3 * I + d];
  }
  const std::vector<hvi::material::MaterialModel> plastic = {hvi::test::plastic_steel()};
  {
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x0, plastic);
    std::vector<double> x = x0, f(24, 0.0);
    auto in = pass_input(x, shear, 1e-6, plastic, 1);
    in.erosion.max_plastic_strain = 0.05;
    int steps = 0;
    while (el.u8(el.col.eroded)[0] == 0 && steps < 20) {
      for (int k = 0; k < 24; ++k) x[k] += 1e-6 * shear[k];
      hvi::fem::calc_forces_for_elements(in, el, f);
      ++steps;
    }
    EXPECT_EQ(el.u8(el.col.eroded)[0], hvi::fem::kErodedPlasticStrain);
    const double eps_p = el.f64(el.col.plastic_strain)[0];
    EXPECT_GT(eps_p, 0.05);
    EXPECT_LT(eps_p, 0.05 + 0.01);  // one step's plastic increment at most (shear 1e-2 -> eps_p < 0.6e-2)
  }
  {
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x0, plastic);
    std::vector<double> f(24, 0.0);
    auto in = pass_input(x0, shear, 0.0, plastic, 1);
    in.erosion.min_time_step = 1.0;  // far above any element dt
    EXPECT_EQ(hvi::fem::calc_forces_for_elements(in, el, f).newly_eroded, 1u);
    EXPECT_EQ(el.u8(el.col.eroded)[0], hvi::fem::kErodedTimeStep);
  }
  {
    hvi::material::MaterialModel spalling = hvi::test::elastic_solid();
    spalling.damage.spall_pressure = -1e6;
    const std::vector<hvi::material::MaterialModel> materials = {spalling};
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x0, materials);
    std::vector<double> x = x0, f(24, 0.0);
    for (int k = 0; k < 24; ++k) x[k] += 1e-6 * expand[k];  // volume +0.3 %: p ~ -500 MPa
    auto in = pass_input(x, expand, 1e-6, materials, 1);
    EXPECT_EQ(hvi::fem::calc_forces_for_elements(in, el, f).newly_eroded, 1u);
    EXPECT_EQ(el.u8(el.col.eroded)[0], hvi::fem::kErodedFailed);
    in.erosion.erode_failed = false;  // the same element kept: failed, it carries no tension
    hvi::fem::ElementSet kept = hvi::test::element_set(hvi::test::kOneHex, x0, materials);
    EXPECT_EQ(hvi::fem::calc_forces_for_elements(in, kept, f).newly_eroded, 0u);
    EXPECT_EQ(kept.u8(kept.col.failed)[0], 1);
    EXPECT_GE(kept.f64(kept.col.pressure)[0], 0.0);
  }
}

// The element's size V0^(1/3) reaches the regularised failure strain (damage.hpp): a cube of edge
// 0.5 m in simple shear with a Johnson-Cook failure strain of 0.05 fails at eps_p = 0.05 as fitted, and
// at 0.05 * 1 / 0.5 = 0.1 when the fit holds at h_ref = 1 m (eps_loc 0). Each step adds about 6e-4.
TEST(FemErosion, FailureStrainScalesWithTheElementSize) {
  std::vector<double> x0 = hvi::test::as_positions(hvi::test::distorted_hex(0.0));
  for (double& xk : x0) xk *= 0.5;
  std::vector<double> shear(24, 0.0);
  for (int I = 0; I < 8; ++I) shear[3 * I] = 1e4 * x0[3 * I + 1];  // shear rate 1e4 1/s
  const auto strain_at_failure = [&](double regularisation_length) {
    hvi::material::MaterialModel steel = hvi::test::plastic_steel();
    steel.damage.kind = hvi::deck::DamageKind::JohnsonCook;
    steel.damage.D1 = 0.05;
    steel.damage.regularisation_length = regularisation_length;
    const std::vector<hvi::material::MaterialModel> materials = {steel};
    hvi::fem::ElementSet el = hvi::test::element_set(hvi::test::kOneHex, x0, materials);
    std::vector<double> x = x0, f(24, 0.0);
    const double dt = 1e-7;
    const auto in = pass_input(x, shear, dt, materials, 1);
    for (int step = 0; step < 400 && el.u8(el.col.eroded)[0] == 0; ++step) {
      for (int k = 0; k < 24; ++k) x[k] += dt * shear[k];
      hvi::fem::calc_forces_for_elements(in, el, f);
    }
    EXPECT_EQ(el.u8(el.col.eroded)[0], hvi::fem::kErodedFailed);
    return el.f64(el.col.plastic_strain)[0];
  };
  const double fitted = strain_at_failure(0.0), regularised = strain_at_failure(1.0);
  EXPECT_GE(fitted, 0.05);
  EXPECT_LT(fitted, 0.05 + 1e-3);
  EXPECT_GE(regularised, 0.1);
  EXPECT_LT(regularised, 0.1 + 1e-3);
}

// 2^3 box of edge-0.5 elements (the centre node moved), steel: every node gets 1/8 of each element
// around it (the centre node of all eight, a corner node of one), the total is rho0 V. Eroding all
// elements but one leaves the nodes of that one active.
TEST(FemErosion, LumpedMassAndActiveNodes) {
  const hvi::test::BoxMesh mesh = hvi::test::box_mesh(2, 0.5, 0.1);
  const std::vector<hvi::material::MaterialModel> steel = {hvi::test::elastic_solid()};
  hvi::fem::ElementSet el = hvi::test::element_set(mesh.connectivity, mesh.position, steel);
  std::vector<double> mass(mesh.nodes(), 0.0);
  hvi::fem::calc_lumped_mass_for_nodes(el, mass);
  EXPECT_NEAR(std::accumulate(mass.begin(), mass.end(), 0.0), 7850.0, 1e-10);
  const std::size_t centre = static_cast<std::size_t>(mesh.node(1, 1, 1));
  EXPECT_NEAR(mass[centre], 7850.0 / 8.0, 1e-10);  // an eighth of all 8 elements: of the whole unit box
  const double corner_element_mass = el.f64(el.col.mass)[0];
  EXPECT_DOUBLE_EQ(mass[0], corner_element_mass / 8.0);

  for (std::size_t e = 1; e < el.n_owned; ++e) el.u8(el.col.eroded)[e] = hvi::fem::kErodedFailed;
  std::vector<std::uint8_t> active(mesh.nodes(), 9);
  hvi::fem::mark_nodes_of_active_elements(el, active);
  EXPECT_EQ(std::accumulate(active.begin(), active.end(), 0), 8);
  for (int I = 0; I < 8; ++I) EXPECT_EQ(active[static_cast<std::size_t>(mesh.connectivity[I])], 1);
}

}  // namespace
