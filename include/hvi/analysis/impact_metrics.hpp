#pragma once
// The impact metrics of thesis 7.2 and 8.1.5: formulas on histories (serial) and on the final
// particle state (collective over the ranks that hold it).
#include <mpi.h>

#include <array>
#include <cstdint>
#include <optional>
#include <span>

namespace hvi::analysis {

using Vec3 = std::array<double, 3>;

// The p-th percentile (0 <= p <= 100) with linear interpolation between the order statistics
// (rank p/100 (n - 1), as numpy's default). Throws std::invalid_argument for no values.
double percentile(std::span<const double> values, double p);

// The smoothed maximum of a force history sampled at a constant interval (7.2.1):
// f_max,s = min(max f, 1.05 p95(f)).
double smoothed_maximum(std::span<const double> force);

// The release time of 7.2: the first time the normal velocity (along the impact direction) of the
// impactor changes its sign from positive (moving into the target) to negative, linearly
// interpolated between the samples; none when it never does.
std::optional<double> release_time(std::span<const double> time, std::span<const double> normal_velocity);

// Motion of a rigid body fitted to a set of particles: mass, centre of mass, mass-averaged velocity
// and the angular velocity omega = I^-1 L about the centre (L the angular momentum, I the inertia
// tensor of the particles as point masses). Collinear or single particles, whose I is singular,
// get the least-squares omega of the pseudo-inverse. Collective.
struct RigidMotion {
  double mass = 0.0;
  std::int64_t particles = 0;
  Vec3 centre{0, 0, 0}, velocity{0, 0, 0}, angular_velocity{0, 0, 0};
};
// The rows r < n with selected[r] != 0 of position, velocity ([3 n]) and mass ([n]).
RigidMotion rigid_motion(std::span<const double> position, std::span<const double> velocity,
                         std::span<const double> mass, std::span<const std::uint8_t> selected, MPI_Comm comm);

// Smallest and largest x . direction over the selected rows r < n (global); {+inf, -inf} for none.
std::array<double, 2> extent_along(std::span<const double> position, std::span<const std::uint8_t> selected,
                                   const Vec3& direction, MPI_Comm comm);

// Angle (radians) between a vector and a unit direction; 0 for a zero vector.
double angle_to(const Vec3& v, const Vec3& direction);

}  // namespace hvi::analysis
