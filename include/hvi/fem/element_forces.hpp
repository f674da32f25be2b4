#pragma once
// CalcForcesForElements (docs/design.md "One coupled step"): one pass over a range of elements that updates
// their material state over the last step and adds their internal forces to the nodes.
//
// Timing (central difference, thesis 3.2.11): at t^n the nodes hold x^n and the velocity v^{n-1/2}
// that took them there from x^{n-1} over dt = t^n - t^{n-1}. The strain rate of the step is taken
// from v^{n-1/2} on the mid-step configuration x^{n-1/2} = x^n - dt/2 v^{n-1/2} (as LS-DYNA does,
// second-order and objective for rotations); density, volume, forces, hourglass and time step use
// x^n. The material update is the one particles use (material::update_material_point).
//
// Per active element:
//   1. L = (1/V) sum_I v_I (x) B_I on x^{n-1/2} (one point), per Gauss point with the mean
//      dilatation (B-bar), or L plus the hourglass gradients at each Gauss point (assumed strain,
//      assumed_strain_hex.cpp); rho^n = m / V(x^n);
//   2. bulk viscosity q^n (bulk_viscosity.hpp) from tr D, rho^n, L_e(x^n) and the sound speed of the
//      last step. Its work enters the energy as LS-DYNA's "p + q" work term, time-centred like the
//      pressure: e += -(q^{n-1} + q^n)/2 (1/rho^n - 1/rho^{n-1}), added before the material update so
//      that the EOS pressure it returns belongs to the heated energy. With the trapezoidal pressure
//      work of the update this is exactly the work -(f^{n-1} + f^n)/2 . (x^n - x^{n-1}) that the
//      leapfrog's kinetic energy sees for a homogeneous deformation. q is kept apart from the pressure
//      (column bulk_viscosity);
//   3. update_material_point (Jaumann rate, EOS, strength, damage; B-bar: at each Gauss point, the
//      element then taking the volume-weighted mean energy and pressure, bbar_hex.cpp), then the nodal
//      forces of sigma = s - (p + q) I and, one point and assumed strain, the hourglass forces of
//      the deck's control (hex_hourglass.hpp);
//   4. the element time step (3.2.17) with the new sound speed;
//   5. erosion checks (erosion.hpp). An element eroded in this pass adds no force and no time step;
//      an inverted one keeps its state of the last step (nothing is computed from a negative volume).
// Eroded elements are skipped. Nothing here communicates: node spans cover owned + ghost nodes, and
// forces on ghost nodes are summed to their owners by the caller.
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvi/deck/model.hpp"
#include "hvi/fem/element_set.hpp"
#include "hvi/fem/erosion.hpp"
#include "hvi/material/material_model.hpp"

namespace hvi::fem {

struct ElementForceInput {
  std::span<const double> node_position;  // [3 n_nodes] x^n
  std::span<const double> node_velocity;  // [3 n_nodes] v^{n-1/2}
  double dt = 0.0;                        // t^n - t^{n-1}; 0 on the first pass (no state change)
  double time = 0.0;                      // t^n
  std::span<const material::MaterialModel> materials;  // indexed by the element's material column
  deck::FemSettings settings;
  // Per body index (may be empty: `settings` for every element): each body's own settings, its
  // element and its hourglass control ([[body]] element, hourglass). In a set that stores 8 points
  // per element (ElementSet(EightPoint)) a body whose element is one-point keeps each element's state
  // in all 8 points; with no body settings every element of such a set is `settings.element`, B-bar
  // if that is one-point.
  std::span<const deck::FemSettings> body_settings;
  ErosionLimits erosion;
  std::size_t first = 0, last = 0;        // element rows [first, last)
  // Per body index (may be empty): the hourglass work of its elements is added here.
  std::span<double> body_hourglass_work;
  // The corners of the interface nodes (parallel/corner_sum_plan.hpp), whose sums the plan takes in
  // an order that does not depend on the partition: per corner (8 row + corner) -1 to add its
  // force to the node's row, else its index in interface_force [3 per index], where it is stored.
  // Empty: every corner adds.
  std::span<const std::int32_t> corner_slot;
  std::span<double> interface_force;
};

struct ElementForceResult {
  double min_time_step = HUGE_VAL;        // over the active elements of the range
  std::int64_t min_time_step_element = -1;  // its row
  double hourglass_work = 0.0;            // J done on the hourglass control over the step (its sum over
                                          // the steps is the hourglass energy; hex_hourglass.hpp)
  std::size_t newly_eroded = 0;
};

// Adds the element forces to node_force ([3 n_nodes], not cleared here).
ElementForceResult calc_forces_for_elements(const ElementForceInput& in, ElementSet& elements,
                                            std::span<double> node_force);

}  // namespace hvi::fem
