#pragma once
// One pass of calc_forces_for_elements over a few elements, for the element unit tests: the nodes at
// mid-step, a velocity, and the forces and states it leaves.
#include <gtest/gtest.h>

#include <cstdint>
#include <vector>

#include "fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"

namespace hvi::test {

// A constant velocity gradient (row-major dv_i/dx_j) for linear fields.
inline constexpr double kGrad[9] = {0.3, -1.1, 0.7, 0.4, -0.9, 0.25, -0.6, 0.8, 0.5};

struct Pass {
  fem::ElementSet elements;
  std::vector<double> force, velocity;
  double power() const {
    double p = 0.0;
    for (std::size_t k = 0; k < force.size(); ++k) p += force[k] * velocity[k];
    return p;
  }
};

// One pass over the elements: the mid-step nodes are `mid`, v the velocity, x^{n-1}, x^n = mid -+ dt/2 v.
// `element` picks the kernel of an EightPoint set (one-point: B-bar).
inline Pass one_pass(fem::ElementFormulation formulation, const std::vector<std::int64_t>& conn,
                     const std::vector<double>& mid, const std::vector<double>& v, double dt,
                     const material::MaterialModel& material, double hourglass_coefficient, double bulk_linear,
                     double bulk_quadratic, deck::ElementKind element = deck::ElementKind::OnePoint) {
  std::vector<double> x_old = mid, x_new = mid;
  for (std::size_t k = 0; k < mid.size(); ++k) {
    x_old[k] -= 0.5 * dt * v[k];
    x_new[k] += 0.5 * dt * v[k];
  }
  const std::vector<material::MaterialModel> materials = {material};
  Pass r{element_set(conn, x_old, materials, formulation), std::vector<double>(mid.size(), 0.0), v};
  fem::ElementForceInput in;
  in.node_position = x_new;
  in.node_velocity = v;
  in.dt = dt;
  in.materials = materials;
  in.settings.element = element;
  in.settings.hourglass_coefficient = hourglass_coefficient;
  in.settings.bulk_linear = bulk_linear;
  in.settings.bulk_quadratic = bulk_quadratic;
  in.first = 0;
  in.last = r.elements.n_owned;
  const auto result = fem::calc_forces_for_elements(in, r.elements, r.force);
  EXPECT_EQ(result.newly_eroded, 0u);
  return r;
}

inline std::vector<double> linear_velocity(const std::vector<double>& x, double scale) {
  std::vector<double> v(x.size());
  for (std::size_t n = 0; n < x.size() / 3; ++n)
    for (int i = 0; i < 3; ++i) {
      const double* g = &kGrad[3 * i];
      v[3 * n + i] = scale * (g[0] * x[3 * n] + g[1] * x[3 * n + 1] + g[2] * x[3 * n + 2]);
    }
  return v;
}

// The patch test on a distorted 3^3 mesh for a linear velocity field: every material point of every
// element carries 2 G dt dev(D), and the interior nodes get no net force (to force_tolerance times
// the force scale 2 G dt |grad v| h^2; bulk viscosity off: it depends on each element's length).
inline void expect_exact_patch(fem::ElementFormulation formulation, deck::ElementKind element,
                               double hourglass_coefficient, double force_tolerance) {
  const double h = 1e-3, dt = 1e-7;
  const BoxMesh mesh = box_mesh(3, h, 0.2);
  const std::vector<double> v = linear_velocity(mesh.position, 100.0);
  const material::MaterialModel steel = elastic_solid();
  const Pass r = one_pass(formulation, mesh.connectivity, mesh.position, v, dt, steel, hourglass_coefficient, 0.0,
                          0.0, element);
  const double trace = 100.0 * (kGrad[0] + kGrad[4] + kGrad[8]);
  const double D[6] = {100.0 * kGrad[0], 100.0 * kGrad[4], 100.0 * kGrad[8], 50.0 * (kGrad[5] + kGrad[7]),
                       50.0 * (kGrad[2] + kGrad[6]), 50.0 * (kGrad[1] + kGrad[3])};
  const double two_g_dt = 2.0 * steel.shear_modulus * dt;
  const auto s = r.elements.f64(r.elements.col.stress_dev);
  for (std::size_t k = 0; k < static_cast<std::size_t>(r.elements.points()) * r.elements.n_owned; ++k)
    for (int c = 0; c < 6; ++c) {
      const double expected = two_g_dt * (c < 3 ? D[c] - trace / 3.0 : D[c]);
      EXPECT_NEAR(s[6 * k + c], expected, 1e-9 * two_g_dt * 100.0) << "point " << k;
    }
  const double scale = two_g_dt * 100.0 * h * h;
  for (std::size_t n = 0; n < mesh.nodes(); ++n) {
    if (!mesh.interior(n)) continue;
    for (int d = 0; d < 3; ++d) EXPECT_NEAR(r.force[3 * n + d], 0.0, force_tolerance * scale) << "node " << n;
  }
}

}  // namespace hvi::test
