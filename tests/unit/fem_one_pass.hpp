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

}  // namespace hvi::test
