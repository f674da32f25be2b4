// The random initial damage D0 = D0max rand^2 of thesis 6.3.1, per point or per grain.
//
// Why grains: with one rand per particle the weak spots sit on the particle lattice, so refining the
// spacing also refines the defects, and the cracks (and fragments) change with it. A grain size fixes
// the defect structure in space: at any spacing below it, the same material points are weak.
#include <cmath>
#include <cstdint>

#include "hvi/material/damage.hpp"

namespace hvi::material {
namespace {

// splitmix64: a well-mixed 64-bit value of a 64-bit key.
std::uint64_t mix(std::uint64_t z) {
  z += 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  return z ^ (z >> 31);
}

// The top 53 bits as a double in [0, 1).
double unit(std::uint64_t z) { return static_cast<double>(z >> 11) * 0x1.0p-53; }

// The realisation's salt: 0 for seed 0, so that seed 0 is the field hvi always drew.
std::uint64_t salt_of(std::uint64_t seed) { return seed == 0 ? 0 : mix(seed); }

// A hash of lattice cell (i, j, k) and a stream number: each cell draws its seed position (streams
// 0-2) and its grain's rand (stream 3) independently.
std::uint64_t cell_hash(std::uint64_t salt, std::int64_t i, std::int64_t j, std::int64_t k, std::uint64_t stream) {
  std::uint64_t z = mix(salt ^ static_cast<std::uint64_t>(i));
  z = mix(z ^ static_cast<std::uint64_t>(j));
  z = mix(z ^ static_cast<std::uint64_t>(k));
  return mix(z ^ stream);
}

// rand of the grain holding x: the nearest seed among the 27 cells around x's cell (a seed further
// than one cell away is never the nearest, as every cell holds one).
double grain_random(const double x[3], double length, std::uint64_t salt) {
  std::int64_t cell[3];
  double local[3];  // x in cell units, relative to its cell's corner: exact for any far-off origin
  for (int c = 0; c < 3; ++c) {
    const double s = x[c] / length;
    const double f = std::floor(s);
    cell[c] = static_cast<std::int64_t>(f);
    local[c] = s - f;
  }
  double nearest = HUGE_VAL;
  std::uint64_t grain = 0;
  for (int di = -1; di <= 1; ++di)
    for (int dj = -1; dj <= 1; ++dj)
      for (int dk = -1; dk <= 1; ++dk) {
        const std::int64_t i = cell[0] + di, j = cell[1] + dj, k = cell[2] + dk;
        const double d[3] = {di + unit(cell_hash(salt, i, j, k, 0)) - local[0],
                             dj + unit(cell_hash(salt, i, j, k, 1)) - local[1],
                             dk + unit(cell_hash(salt, i, j, k, 2)) - local[2]};
        const double r2 = d[0] * d[0] + d[1] * d[1] + d[2] * d[2];
        if (r2 < nearest) {
          nearest = r2;
          grain = cell_hash(salt, i, j, k, 3);
        }
      }
  return unit(grain);
}

}  // namespace

double initial_damage(const deck::DamageParams& params, std::uint64_t global_id, const double x[3]) {
  if (!(params.initial_max > 0.0)) return 0.0;
  const std::uint64_t salt = salt_of(params.initial_seed);
  const double random = params.initial_length > 0.0 ? grain_random(x, params.initial_length, salt)
                                                    : unit(mix(salt ^ global_id));
  return params.initial_max * random * random;
}

}  // namespace hvi::material
