#include "hvi/analysis/impact_metrics.hpp"

#include <Eigen/Dense>
#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace hvi::analysis {

double percentile(std::span<const double> values, double p) {
  if (values.empty()) throw std::invalid_argument("percentile of no values");
  if (!(p >= 0.0 && p <= 100.0)) throw std::invalid_argument("percentile outside [0, 100]");
  std::vector<double> sorted(values.begin(), values.end());
  std::sort(sorted.begin(), sorted.end());
  const double rank = p / 100.0 * static_cast<double>(sorted.size() - 1);
  const std::size_t below = static_cast<std::size_t>(std::floor(rank));
  const std::size_t above = std::min(below + 1, sorted.size() - 1);
  const double fraction = rank - static_cast<double>(below);
  return sorted[below] + fraction * (sorted[above] - sorted[below]);
}

double smoothed_maximum(std::span<const double> force) {
  const double largest = *std::max_element(force.begin(), force.end());
  return std::min(largest, 1.05 * percentile(force, 95.0));
}

std::optional<double> release_time(std::span<const double> time, std::span<const double> normal_velocity) {
  const std::size_t n = std::min(time.size(), normal_velocity.size());
  for (std::size_t k = 1; k < n; ++k) {
    const double before = normal_velocity[k - 1], after = normal_velocity[k];
    if (before > 0.0 && after <= 0.0)
      return time[k - 1] + (time[k] - time[k - 1]) * before / (before - after);
  }
  return std::nullopt;
}

RigidMotion rigid_motion(std::span<const double> position, std::span<const double> velocity,
                         std::span<const double> mass, std::span<const std::uint8_t> selected, MPI_Comm comm) {
  const std::size_t n = selected.size();
  // Pass 1: mass, first moments of position and velocity, count.
  double first[8] = {0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t r = 0; r < n; ++r) {
    if (!selected[r]) continue;
    first[0] += mass[r];
    for (int c = 0; c < 3; ++c) {
      first[1 + c] += mass[r] * position[3 * r + c];
      first[4 + c] += mass[r] * velocity[3 * r + c];
    }
    first[7] += 1.0;
  }
  MPI_Allreduce(MPI_IN_PLACE, first, 8, MPI_DOUBLE, MPI_SUM, comm);
  RigidMotion motion;
  motion.mass = first[0];
  motion.particles = static_cast<std::int64_t>(first[7]);
  if (motion.mass <= 0.0) return motion;
  for (int c = 0; c < 3; ++c) {
    motion.centre[c] = first[1 + c] / motion.mass;
    motion.velocity[c] = first[4 + c] / motion.mass;
  }
  // Pass 2, about the centre: angular momentum (3) and inertia tensor (6: xx yy zz yz xz xy).
  double second[9] = {0, 0, 0, 0, 0, 0, 0, 0, 0};
  for (std::size_t r = 0; r < n; ++r) {
    if (!selected[r]) continue;
    const Eigen::Vector3d x(position[3 * r] - motion.centre[0], position[3 * r + 1] - motion.centre[1],
                            position[3 * r + 2] - motion.centre[2]);
    const Eigen::Vector3d u(velocity[3 * r] - motion.velocity[0], velocity[3 * r + 1] - motion.velocity[1],
                            velocity[3 * r + 2] - motion.velocity[2]);
    const double m = mass[r];
    const Eigen::Vector3d l = m * x.cross(u);
    const double x2 = x.squaredNorm();
    for (int c = 0; c < 3; ++c) second[c] += l[c];
    second[3] += m * (x2 - x[0] * x[0]);
    second[4] += m * (x2 - x[1] * x[1]);
    second[5] += m * (x2 - x[2] * x[2]);
    second[6] -= m * x[1] * x[2];
    second[7] -= m * x[0] * x[2];
    second[8] -= m * x[0] * x[1];
  }
  MPI_Allreduce(MPI_IN_PLACE, second, 9, MPI_DOUBLE, MPI_SUM, comm);
  Eigen::Matrix3d inertia;
  inertia << second[3], second[8], second[7], second[8], second[4], second[6], second[7], second[6], second[5];
  const Eigen::Vector3d angular_momentum(second[0], second[1], second[2]);
  const Eigen::Vector3d omega = inertia.completeOrthogonalDecomposition().solve(angular_momentum);
  for (int c = 0; c < 3; ++c) motion.angular_velocity[c] = omega[c];
  return motion;
}

std::array<double, 2> extent_along(std::span<const double> position, std::span<const std::uint8_t> selected,
                                   const Vec3& direction, MPI_Comm comm) {
  double range[2] = {std::numeric_limits<double>::infinity(), std::numeric_limits<double>::infinity()};
  for (std::size_t r = 0; r < selected.size(); ++r) {
    if (!selected[r]) continue;
    const double s = position[3 * r] * direction[0] + position[3 * r + 1] * direction[1] +
                     position[3 * r + 2] * direction[2];
    range[0] = std::min(range[0], s);
    range[1] = std::min(range[1], -s);
  }
  MPI_Allreduce(MPI_IN_PLACE, range, 2, MPI_DOUBLE, MPI_MIN, comm);
  return {range[0], -range[1]};
}

double angle_to(const Vec3& v, const Vec3& direction) {
  const double norm = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
  if (norm == 0.0) return 0.0;
  const double cosine = (v[0] * direction[0] + v[1] * direction[1] + v[2] * direction[2]) / norm;
  return std::acos(std::clamp(cosine, -1.0, 1.0));
}

}  // namespace hvi::analysis
