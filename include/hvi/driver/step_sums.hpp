#pragma once
// The named ledger of one step (docs/design.md "One coupled step"): everything the kick adds up over
// this rank's particles, nodes and elements at t^n, summed over the ranks in one reduction. Each
// entry has a name here; visit() lists them in one fixed order, which is the layout of the
// reduction, so adding an entry is one line and nothing is addressed by position.
#include <mpi.h>

#include <array>
#include <vector>

namespace hvi::driver {

using Vec3d = std::array<double, 3>;

// Per deck body (LS-DYNA's matsum, and what metrics.csv and history.csv report per body).
struct BodySums {
  double kinetic = 0.0;
  double internal = 0.0;        // particles, and the active elements
  double hourglass_work = 0.0;  // done on its elements' hourglass control by the last element pass
  double mass = 0.0;
  Vec3d momentum{0, 0, 0};
  double unfailed_mass = 0.0;   // of its particles that have not failed, and all its nodes
  Vec3d unfailed_momentum{0, 0, 0};
  // The force the other bodies exert on it (thesis 7.2's surface force): the sum of m a over its
  // particles (internal pairs cancel) plus the contact forces on its points and, on its nodes, the
  // forces of the particles tied to them.
  Vec3d contact_force{0, 0, 0};

  template <class Visit>
  void visit(Visit&& f) {
    f(kinetic), f(internal), f(hourglass_work), f(mass);
    for (double& x : momentum) f(x);
    f(unfailed_mass);
    for (double& x : unfailed_momentum) f(x);
    for (double& x : contact_force) f(x);
  }
};

struct StepSums {
  // The integrated points at t^n: particles that move on their own, and nodes with the mass of the
  // particles tied to them (a tied particle is counted through its nodes).
  double kinetic = 0.0;
  double internal = 0.0;           // particles and active elements, sum m e
  double mass = 0.0;
  Vec3d momentum{0, 0, 0};
  Vec3d angular_momentum{0, 0, 0};  // about the origin, sum m x^n x v^n
  // Prescribed velocities ([[boundary]]): the work of their impulses over [t^{n-1/2}, t^n] and
  // over [t^n, t^{n+1/2}].
  double constraint_work_to_step = 0.0, constraint_work_after_step = 0.0;
  // The coupling phase's penalty forces (segment and particle contact): their work over the same
  // two half kicks.
  double contact_work_to_step = 0.0, contact_work_after_step = 0.0;
  // Walls: the penalty energy stored at t^n and the friction's power.
  double wall_energy = 0.0, wall_friction_power = 0.0;
  // Ties (driver/ties.hpp): the work of the tied particles' forces on the nodes over the two half
  // kicks (the energy the ties carry into the FE bodies), and how many ties have been released.
  double tie_work_to_step = 0.0, tie_work_after_step = 0.0;
  double ties_released = 0.0;
  // Elements: hourglass work of the last pass; eroded elements' mass and frozen energy, their count
  // and their counts by reason (fem::ErosionBits in bit order).
  double hourglass_work = 0.0, eroded_mass = 0.0, eroded_energy = 0.0, eroded_count = 0.0;
  std::array<double, 4> eroded_by_reason{0, 0, 0, 0};
  std::vector<BodySums> body;

  explicit StepSums(std::size_t bodies = 0) : body(bodies) {}

  template <class Visit>
  void visit(Visit&& f) {
    f(kinetic), f(internal), f(mass);
    for (double& x : momentum) f(x);
    for (double& x : angular_momentum) f(x);
    f(constraint_work_to_step), f(constraint_work_after_step);
    f(contact_work_to_step), f(contact_work_after_step);
    f(wall_energy), f(wall_friction_power), f(tie_work_to_step), f(tie_work_after_step), f(ties_released);
    f(hourglass_work), f(eroded_mass), f(eroded_energy), f(eroded_count);
    for (double& x : eroded_by_reason) f(x);
    for (BodySums& b : body) b.visit(f);
  }

  // Every entry summed over the ranks of comm (one MPI_Allreduce). Collective.
  void sum_over_ranks(MPI_Comm comm);
};

}  // namespace hvi::driver
