#include "hvi/driver/fragment_detection.hpp"

#include <algorithm>
#include <cstdio>
#include <stdexcept>

#include "hvi/analysis/global_median.hpp"

namespace hvi::driver {

namespace {

// Same default as hvi fragments: about 1.6 spacings at h = 1.3 spacings, so face and edge
// neighbours of a lattice are linked and a crack opened by half a spacing separates.
constexpr double kEpsPerSmoothingLength = 1.2;

}  // namespace

DetectedFragments detect_fragments(const Simulation& sim, const deck::FragmentSettings& settings,
                                   const std::vector<int>& bodies) {
  const sph::ParticleSet& p = sim.particles();
  const std::size_t rows = p.n_total();
  const auto body = p.i32(p.col.body);
  std::vector<std::uint8_t> excluded(rows);
  for (std::size_t r = 0; r < rows; ++r)
    excluded[r] = std::find(bodies.begin(), bodies.end(), body[r]) == bodies.end();

  DetectedFragments detected;
  if (settings.eps) {
    detected.eps = *settings.eps;
  } else {
    const auto h = p.f64(p.col.smoothing_length);
    std::vector<double> clustered_h;
    for (std::size_t r = 0; r < p.n_owned; ++r)
      if (!excluded[r]) clustered_h.push_back(h[r]);
    detected.eps = kEpsPerSmoothingLength *
                   analysis::global_median_of_positive(clustered_h, sim.comm()).value_or(sim.halo_reach());
  }
  // The simulation's ghosts reach support x h_max >= 2 h_max, or eps when the deck sets it
  // (Simulation::rebuild), so this holds unless the halo logic changed.
  if (detected.eps > sim.halo_reach())
    throw std::logic_error("fragment detection: eps " + std::to_string(detected.eps) + " exceeds the ghost reach " +
                           std::to_string(sim.halo_reach()));

  analysis::ClusterOptions options;
  options.method = settings.method == deck::FragmentMethod::Dbscan ? analysis::ClusterOptions::Dbscan
                                                                   : analysis::ClusterOptions::Connectivity;
  options.eps = detected.eps;
  options.min_points = settings.min_points;
  options.dust = settings.dust;
  options.skip_failed = settings.skip_failed;

  analysis::PointSet points;
  points.n_owned = p.n_owned;
  points.position = p.f64(p.col.position).first(3 * rows);
  points.id = p.id().first(rows);
  points.failed = p.u8(p.col.failed).first(rows);
  points.excluded = excluded;
  points.mass = p.f64(p.col.mass).first(p.n_owned);
  points.velocity = sim.velocity_at_step();
  detected.result = analysis::find_fragments(points, sim.halo(), options, sim.comm());
  return detected;
}

std::string fragment_table_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "fragments_%06d.csv", index);
  return name;
}

}  // namespace hvi::driver
