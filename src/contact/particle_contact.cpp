#include "hvi/contact/particle_contact.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/sph/kernels.hpp"
#include "hvi/sph/pair_activity.hpp"

namespace hvi::contact {

namespace {

// r_a of the pair's contact distance, before and after the t = 0 cap.
double uncapped_contact_radius(const ParticleContactInput& in, const deck::ContactPair& pair, std::size_t a) {
  const double size = pair.distance_basis == deck::DistanceBasis::Spacing ? in.spacing[a] : in.smoothing_length[a];
  return 0.5 * pair.contact_distance * size;
}
double contact_radius(const ParticleContactInput& in, const deck::ContactPair& pair, std::size_t a) {
  return std::min(uncapped_contact_radius(in, pair, a), in.cap[a]);
}

}  // namespace

void cap_particle_contact_radii(const ParticleContactInput& in, std::span<double> cap) {
  std::fill(cap.begin(), cap.begin() + static_cast<std::ptrdiff_t>(in.n_owned), HUGE_VAL);
  const sph::NeighbourList& list = *in.list;
  for (std::size_t a = 0; a < list.rows(); ++a)
    for (std::int32_t j = list.offsets[a]; j < list.offsets[a + 1]; ++j) {
      const std::size_t b = static_cast<std::size_t>(list.neighbours[j]);
      if (in.pair_of[in.body[a] * in.bodies + in.body[b]] < 0) continue;
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double r = in.position[3 * a + c] - in.position[3 * b + c];
        d2 += r * r;
      }
      const double half = 0.5 * std::sqrt(d2);
      if (a < in.n_owned) cap[a] = std::min(cap[a], half);
      if (b < in.n_owned) cap[b] = std::min(cap[b], half);
    }
}

std::vector<ParticleOverlap> find_particle_overlaps(const ParticleContactInput& in) {
  const std::size_t pairs = in.pairs.size();
  // Per owned particle and pair: the other body's colour sum_b V_b W(x_a - x_b, h_b) and the same
  // weighted by s_b (for the depth).
  std::vector<double> colour(in.n_owned * pairs, 0.0), weighted_spacing(in.n_owned * pairs, 0.0);
  std::vector<std::uint8_t> close(in.n_owned * pairs, 0);  // within the uncapped contact distance
  const auto add = [&](std::size_t row, std::size_t other, int pair, double r) {
    if (row >= in.n_owned) return;
    const double w = in.mass[other] / in.density[other] * sph::kernel_value<sph::CubicSpline>(r, in.smoothing_length[other]);
    colour[row * pairs + pair] += w;
    weighted_spacing[row * pairs + pair] += w * in.spacing[other];
  };
  const sph::NeighbourList& list = *in.list;
  for (const std::int32_t row : list.visit) {  // key order (neighbour_list.hpp): the same bits on any partition
    const std::size_t a = static_cast<std::size_t>(row);
    for (std::int32_t j = list.offsets[a]; j < list.offsets[a + 1]; ++j) {
      const std::size_t b = static_cast<std::size_t>(list.neighbours[j]);
      const int pair = in.pair_of[in.body[a] * in.bodies + in.body[b]];
      if (pair < 0) continue;
      double d2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        const double r = in.position[3 * a + c] - in.position[3 * b + c];
        d2 += r * r;
      }
      add(a, b, pair, std::sqrt(d2));
      add(b, a, pair, std::sqrt(d2));
      const double reach = uncapped_contact_radius(in, in.pairs[pair], a) + uncapped_contact_radius(in, in.pairs[pair], b);
      if (d2 < reach * reach) {
        if (a < in.n_owned) close[a * pairs + pair] = 1;
        if (b < in.n_owned) close[b * pairs + pair] = 1;
      }
    }
  }
  std::vector<ParticleOverlap> overlap(pairs);
  for (std::size_t a = 0; a < in.n_owned; ++a)
    for (std::size_t k = 0; k < pairs; ++k) {
      const double C = colour[a * pairs + k];
      if (C <= kInsideColour) {
        overlap[k].close += close[a * pairs + k];
        continue;
      }
      const double s_other = weighted_spacing[a * pairs + k] / C;
      overlap[k].count += 1;
      overlap[k].depth = std::max(overlap[k].depth, (std::min(C, 1.0) - kInsideColour) / kColourSlope * s_other +
                                                        0.5 * in.spacing[a]);
    }
  return overlap;
}

ParticleContactResult calc_particle_contact_forces(const ParticleContactInput& in, std::span<double> force) {
  ParticleContactResult result;
  result.pair_force.assign(in.pairs.size(), {0, 0, 0});
  const sph::NeighbourList& list = *in.list;
  std::vector<double> stiffness_sum(in.position.size() / 3, 0.0);  // rows >= n_owned: scratch
  for (const std::int32_t row : list.visit) {  // key order (neighbour_list.hpp): the same bits on any partition
    const std::size_t a = static_cast<std::size_t>(row);
    if (in.failed[a] == sph::Removed) continue;  // failed particles still touch, in compression
    for (std::int32_t j = list.offsets[a]; j < list.offsets[a + 1]; ++j) {
      const std::size_t b = static_cast<std::size_t>(list.neighbours[j]);
      if (in.failed[b] == sph::Removed) continue;
      const int p = in.pair_of[in.body[a] * in.bodies + in.body[b]];
      if (p < 0) continue;
      const deck::ContactPair& pair = in.pairs[p];
      double r[3], d2 = 0.0;
      for (int c = 0; c < 3; ++c) {
        r[c] = in.position[3 * a + c] - in.position[3 * b + c];
        d2 += r[c] * r[c];
      }
      const double reach = contact_radius(in, pair, a) + contact_radius(in, pair, b);
      if (d2 >= reach * reach || d2 == 0.0) continue;
      const double d = std::sqrt(d2);
      double n[3];
      for (int c = 0; c < 3; ++c) n[c] = r[c] / d;
      const double Ka = in.wave_modulus[in.material[a]], Kb = in.wave_modulus[in.material[b]];
      const double k = pair.penalty_scale * (2.0 * Ka * Kb / (Ka + Kb)) * 0.5 * (in.spacing[a] + in.spacing[b]);
      const double m_star = in.mass[a] * in.mass[b] / (in.mass[a] + in.mass[b]);
      double v[3], vn = 0.0;
      for (int c = 0; c < 3; ++c) {
        v[c] = in.velocity[3 * a + c] - in.velocity[3 * b + c];
        vn += v[c] * n[c];
      }
      const double fn = std::max(0.0, k * (reach - d) - pair.damping * 2.0 * std::sqrt(k * m_star) * vn);
      stiffness_sum[a] += k;
      stiffness_sum[b] += k;
      if (fn <= 0.0) continue;
      ++result.touching;
      double f[3];
      for (int c = 0; c < 3; ++c) f[c] = fn * n[c];
      if (pair.friction > 0.0) {
        double vt[3], speed2 = 0.0;
        for (int c = 0; c < 3; ++c) {
          vt[c] = v[c] - vn * n[c];
          speed2 += vt[c] * vt[c];
        }
        if (speed2 > 0.0) {
          const double speed = std::sqrt(speed2);
          const double ft = std::min(pair.friction * fn, m_star * speed / in.dt_kick);
          for (int c = 0; c < 3; ++c) f[c] -= ft * vt[c] / speed;
        }
      }
      for (int c = 0; c < 3; ++c) {
        force[3 * a + c] += f[c];
        force[3 * b + c] -= f[c];
      }
      // The force on the first body's owned particles (a pair with a ghost is also listed on the
      // ghost's rank, which adds its own owned side).
      const bool a_first = in.body[a] == pair.first;
      for (int c = 0; c < 3; ++c) {
        if (a_first && a < in.n_owned) result.pair_force[p][c] += f[c];
        if (!a_first && b < in.n_owned) result.pair_force[p][c] -= f[c];
      }
    }
  }
  for (std::size_t a = 0; a < in.n_owned; ++a)
    if (stiffness_sum[a] > 0.0)
      result.stiffest_frequency = std::max(result.stiffest_frequency, std::sqrt(2.0 * stiffness_sum[a] / in.mass[a]));
  return result;
}

}  // namespace hvi::contact
