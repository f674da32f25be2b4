#include "hvi/contact/walls.hpp"

#include <algorithm>
#include <cmath>

namespace hvi::contact {

double contact_radius(const std::vector<deck::Wall>& walls, const double* x, double spacing) {
  double r = 0.5 * spacing;
  for (const deck::Wall& wall : walls) {
    const double d = (x[0] - wall.point[0]) * wall.normal[0] + (x[1] - wall.point[1]) * wall.normal[1] +
                     (x[2] - wall.point[2]) * wall.normal[2];
    if (d > 0.0) r = std::min(r, d);
  }
  return r;
}

WallResult calc_wall_forces_for_particles(const std::vector<deck::Wall>& walls, const WallInput& in,
                                          std::span<double> force) {
  WallResult result;
  result.normal_force.assign(walls.size(), 0.0);
  for (std::size_t w = 0; w < walls.size(); ++w) {
    const deck::Wall& wall = walls[w];
    const double* p = wall.point.data();
    const double* nrm = wall.normal.data();
    for (std::size_t i = 0; i < in.n; ++i) {
      const double* x = &in.position[3 * i];
      const double d = (x[0] - p[0]) * nrm[0] + (x[1] - p[1]) * nrm[1] + (x[2] - p[2]) * nrm[2];
      const double s = in.spacing[i];
      const double delta = in.contact_radius[i] - d;
      const double k = wall.penalty * in.wave_modulus[in.material[i]] * s;
      if (delta <= 0.0) {
        // A particle that can reach the wall within the longest next step (its speed towards it
        // unchanged) already sets the spring's step. Arriving at the longer free-flight step, it
        // would penetrate deeper before the force starts; the energy of that penetration is an
        // error (docs/measurements.md "Energy at contact onset").
        const double* v = &in.velocity[3 * i];
        const double approach = -(v[0] * nrm[0] + v[1] * nrm[1] + v[2] * nrm[2]);
        if (approach * in.next_step > -delta)
          result.stiffest_frequency = std::max(result.stiffest_frequency, std::sqrt(k / in.mass[i]));
        continue;
      }
      const double fn = k * delta;
      result.contact_energy += 0.5 * k * delta * delta;
      result.normal_force[w] += fn;
      result.stiffest_frequency = std::max(result.stiffest_frequency, std::sqrt(k / in.mass[i]));
      double* f = &force[3 * i];
      for (int c = 0; c < 3; ++c) f[c] += fn * nrm[c];
      if (wall.friction <= 0.0) continue;
      const double* v = &in.velocity[3 * i];
      const double vn = v[0] * nrm[0] + v[1] * nrm[1] + v[2] * nrm[2];
      const double vt[3] = {v[0] - vn * nrm[0], v[1] - vn * nrm[1], v[2] - vn * nrm[2]};
      const double speed = std::sqrt(vt[0] * vt[0] + vt[1] * vt[1] + vt[2] * vt[2]);
      if (speed <= 0.0) continue;
      const double ft = std::min(wall.friction * fn, in.mass[i] * speed / in.dt_kick);
      for (int c = 0; c < 3; ++c) f[c] -= ft * vt[c] / speed;
      result.friction_power -= ft * speed;
    }
  }
  return result;
}

}  // namespace hvi::contact
