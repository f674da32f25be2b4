// [fragments] and [metrics]: what the run analyses (docs/deck.md; thesis 4.5, 7.2, 8.1.5).
#include <algorithm>
#include <cmath>

#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

std::vector<std::string> body_names(const std::vector<Body>& bodies) {
  std::vector<std::string> names;
  for (const Body& body : bodies) names.push_back(body.name);
  return names;
}

// The body a name stands for in an analysis: a hybrid plate's SPH core.
int analysed_body(const TableReader& entry, std::string_view key, const std::vector<Body>& bodies,
                  const std::vector<HybridPlate>& hybrids) {
  const BodyNames names(bodies, hybrids);
  return names.of(entry, key).front();
}

}  // namespace

FragmentSettings parse_fragments(const TableReader& fragments, const std::vector<Body>& bodies,
                                 const std::vector<Material>& materials, const std::vector<HybridPlate>& hybrids) {
  fragments.reject_unknown_keys({"method", "eps", "min_points", "dust", "skip_failed", "bodies"});
  FragmentSettings settings;
  settings.method = fragments
                        .optional_choice<FragmentMethod>("method", {{"connectivity", FragmentMethod::Connectivity},
                                                                    {"dbscan", FragmentMethod::Dbscan}})
                        .value_or(settings.method);
  settings.eps = fragments.optional_number("eps", Range::above(0));
  if (fragments.has("min_points") && settings.method != FragmentMethod::Dbscan)
    fragments.fail("min_points", "only applies to method = \"dbscan\"");
  settings.min_points = static_cast<int>(
      fragments.optional_integer("min_points", Range::closed(1, 1e6)).value_or(settings.min_points));
  settings.dust = static_cast<int>(fragments.optional_integer("dust", Range::closed(0, 1e9)).value_or(settings.dust));
  settings.skip_failed = fragments.optional_bool("skip_failed").value_or(settings.skip_failed);
  if (fragments.has("bodies")) {
    const BodyNames names(bodies, hybrids);
    for (const std::string& name : fragments.name_list("bodies", names.allowed()))
      settings.bodies.push_back(names.of_name(name).front());
    std::sort(settings.bodies.begin(), settings.bodies.end());
    settings.bodies.erase(std::unique(settings.bodies.begin(), settings.bodies.end()), settings.bodies.end());
    if (settings.bodies.empty()) fragments.fail("bodies", "must name at least one [[body]]");
  } else {
    // Explosive products are a gas, not fragments.
    for (std::size_t b = 0; b < bodies.size(); ++b)
      if (!materials[bodies[b].material].explosive.present) settings.bodies.push_back(static_cast<int>(b));
    if (settings.bodies.empty())
      fragments.fail_here("bodies", "every body is an explosive: name the bodies to cluster in bodies = [...]");
  }
  settings.where = fragments.location();
  return settings;
}

MetricsSettings parse_metrics(const TableReader& metrics, const std::vector<Body>& bodies,
                              const std::vector<HybridPlate>& hybrids) {
  metrics.reject_unknown_keys({"impactor", "target", "direction"});
  MetricsSettings settings;
  const std::vector<std::string> names = body_names(bodies);
  if (metrics.has("impactor")) settings.impactor = analysed_body(metrics, "impactor", bodies, hybrids);
  if (metrics.has("target")) settings.target = analysed_body(metrics, "target", bodies, hybrids);
  if (settings.impactor >= 0 && settings.impactor == settings.target)
    metrics.fail("target", "must be another body than the impactor");
  settings.direction = metrics.optional_direction("direction");
  if (!settings.direction && settings.impactor >= 0) {
    const Vec3& v = bodies[settings.impactor].velocity;
    const double speed = std::sqrt(v[0] * v[0] + v[1] * v[1] + v[2] * v[2]);
    if (speed == 0.0)
      metrics.fail_here("direction", "the impactor '" + names[settings.impactor] +
                                         "' has no initial velocity: give the impact direction");
    settings.direction = Vec3{v[0] / speed, v[1] / speed, v[2] / speed};
  }
  if (!settings.direction && settings.impactor < 0 && settings.target >= 0)
    metrics.fail_here("direction", "a target without an impactor needs the impact direction");
  settings.where = metrics.location();
  return settings;
}

}  // namespace hvi::deck::detail
