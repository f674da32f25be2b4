#include "hvi/driver/point_integrator.hpp"

#include <cmath>

namespace hvi::driver {

void StepSums::sum_over_ranks(MPI_Comm comm) {
  std::vector<double> packed;
  visit([&](double& x) { packed.push_back(x); });
  MPI_Allreduce(MPI_IN_PLACE, packed.data(), static_cast<int>(packed.size()), MPI_DOUBLE, MPI_SUM, comm);
  std::size_t k = 0;
  visit([&](double& x) { x = packed[k++]; });
}

void kick_points(const PointSet& p, double first, double second, bool final, StepSums& sums) {
  const auto has = [](auto span) { return !span.empty(); };
  for (std::size_t i = 0; i < p.n; ++i) {
    const bool follows = has(p.follows) && p.follows[i];
    BodySums& own = sums.body[p.body[i]];
    if (has(p.internal_energy)) {
      // The viscous heating rate at t^n acts over the same two halves as the acceleration.
      const double m = p.mass[i];
      const double internal = m * (p.internal_energy[i] + first * p.heating_rate[i]);
      sums.internal += internal;
      own.internal += internal;
      if (!final) p.internal_energy[i] += (first + second) * p.heating_rate[i];
    }
    double coupled[3] = {0, 0, 0}, tied_force[3] = {0, 0, 0};
    for (int c = 0; c < 3; ++c) {
      coupled[c] = has(p.coupling_force) ? p.coupling_force[3 * i + c] : 0.0;
      tied_force[c] = has(p.tie_force) ? p.tie_force[3 * i + c] : 0.0;
      own.contact_force[c] +=
          coupled[c] + tied_force[c] + (has(p.acceleration) ? p.mass[i] * p.acceleration[3 * i + c] : 0.0);
    }
    if (follows) {
      // Moved by its segment: the nodes carry its inertia and its force; v^n is not known here.
      for (int c = 0; c < 3; ++c) p.velocity_at_step[3 * i + c] = p.velocity[3 * i + c];
      continue;
    }
    const double own_mass = p.mass[i];
    const double tied = has(p.tied_mass) ? p.tied_mass[i] : 0.0;
    const double m = own_mass + tied;
    const double* x = &p.position[3 * i];
    double kinetic2 = 0.0, v_step[3];
    for (int c = 0; c < 3; ++c) {
      double f = coupled[c];
      if (has(p.force)) f += p.force[3 * i + c];
      if (has(p.wall_force)) f += p.wall_force[3 * i + c];
      if (has(p.tie_force)) f += tied_force[c];
      const double a = (has(p.acceleration) ? p.acceleration[3 * i + c] : 0.0) + f / m;
      const double v_old = p.velocity[3 * i + c];
      double v_half = v_old + first * a;   // v^n
      double v_new = v_half + second * a;  // v^{n+1/2}
      if (p.fix_mask[i] & (1u << c)) {
        // A constraint acts as an impulse J = m (v_set - v_free) at each half kick and does J times
        // the mean velocity across its jump: from v_old to v_set, then from v_set (its free value
        // v_set + second a) back to v_set.
        const double v_set = p.fix_velocity[3 * i + c];
        sums.constraint_work_to_step += m * (v_set - v_half) * 0.5 * (v_old + v_set);
        sums.constraint_work_after_step -= m * second * a * v_set;
        v_half = v_new = v_set;
      }
      // The coupling force's work over each half kick, at the velocities the point really has (on
      // a prescribed component the constraint's impulse books the rest).
      sums.contact_work_to_step += coupled[c] * first * 0.5 * (v_old + v_half);
      sums.contact_work_after_step += coupled[c] * second * 0.5 * (v_half + v_new);
      sums.tie_work_to_step += tied_force[c] * first * 0.5 * (v_old + v_half);
      sums.tie_work_after_step += tied_force[c] * second * 0.5 * (v_half + v_new);
      p.velocity_at_step[3 * i + c] = v_step[c] = v_half;
      kinetic2 += v_half * v_half;
      if (!final) p.velocity[3 * i + c] = v_new;
    }
    const Vec3d angular{x[1] * v_step[2] - x[2] * v_step[1], x[2] * v_step[0] - x[0] * v_step[2],
                        x[0] * v_step[1] - x[1] * v_step[0]};
    sums.kinetic += 0.5 * m * kinetic2;
    sums.mass += m;
    for (int c = 0; c < 3; ++c) {
      sums.momentum[c] += m * v_step[c];
      sums.angular_momentum[c] += m * angular[c];
    }
    // Per body: the node's own mass to its body, the tied particles' share to theirs.
    const bool unfailed = !has(p.failed) || !p.failed[i];
    const auto add_body = [&](BodySums& b, double mass) {
      b.kinetic += 0.5 * mass * kinetic2;
      b.mass += mass;
      if (unfailed) b.unfailed_mass += mass;
      for (int c = 0; c < 3; ++c) {
        b.momentum[c] += mass * v_step[c];
        if (unfailed) b.unfailed_momentum[c] += mass * v_step[c];
      }
    };
    add_body(own, own_mass);
    if (tied > 0.0) add_body(sums.body[p.tied_body[i]], tied);
  }
}

bool drift_points(const PointSet& p, double dt) {
  bool finite = true;
  for (std::size_t i = 0; i < p.n; ++i) {
    if (!p.follows.empty() && p.follows[i]) continue;
    for (int c = 0; c < 3; ++c) {
      double& x = p.position[3 * i + c];
      x += dt * p.velocity[3 * i + c];
      finite &= std::isfinite(x);
    }
  }
  return finite;
}

}  // namespace hvi::driver
