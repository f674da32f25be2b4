#include "hvi/driver/impact_metrics_output.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <limits>
#include <map>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <vector>

#include "hvi/analysis/impact_metrics.hpp"
#include "hvi/core/timers.hpp"
#include "hvi/driver/fragment_detection.hpp"

namespace hvi::driver {

namespace {

using analysis::Vec3;

struct Metric {
  std::string name;
  double value;
  std::string unit;
  std::string meaning;
};

// history.csv as columns by name.
std::map<std::string, std::vector<double>> read_history(const std::string& path) {
  std::ifstream in(path);
  if (!in) throw std::runtime_error("cannot read " + path);
  std::string line;
  std::getline(in, line);
  std::vector<std::string> names;
  std::stringstream header(line);
  for (std::string name; std::getline(header, name, ',');) names.push_back(name);
  std::map<std::string, std::vector<double>> columns;
  while (std::getline(in, line)) {
    std::stringstream row(line);
    std::vector<double> values;
    for (std::string cell; std::getline(row, cell, ',');) values.push_back(std::strtod(cell.c_str(), nullptr));
    if (values.size() != names.size()) continue;  // a truncated row of an interrupted run
    for (std::size_t k = 0; k < names.size(); ++k) columns[names[k]].push_back(values[k]);
  }
  return columns;
}

// The contact force metrics of every body and the impactor's release time (rank 0).
std::vector<Metric> history_metrics(const deck::Model& model, const std::string& history) {
  std::vector<Metric> metrics;
  const auto columns = read_history(history);
  for (const deck::Body& body : model.bodies) {
    const auto it = columns.find("contact_force_" + body.name);
    if (it == columns.end() || it->second.empty()) continue;
    metrics.push_back({"contact_force_max_" + body.name, *std::max_element(it->second.begin(), it->second.end()), "N",
                       "largest force of the other bodies on " + body.name});
    metrics.push_back({"contact_force_smoothed_max_" + body.name, analysis::smoothed_maximum(it->second), "N",
                       "min(max f, 1.05 p95(f)) of that force (thesis 7.2.1)"});
  }
  const deck::MetricsSettings& m = model.metrics;
  if (m.impactor >= 0) {
    const std::string& name = model.bodies[m.impactor].name;
    const std::vector<double>& time = columns.at("time");
    std::vector<double> normal(time.size(), 0.0);
    const char* axes[3] = {"_x", "_y", "_z"};
    for (int c = 0; c < 3; ++c) {
      const std::vector<double>& v = columns.at("velocity_" + name + axes[c]);
      for (std::size_t k = 0; k < normal.size(); ++k) normal[k] += v[k] * (*m.direction)[c];
    }
    const auto release = analysis::release_time(time, normal);
    metrics.push_back({"release_time", release.value_or(std::numeric_limits<double>::quiet_NaN()), "s",
                       "when the impactor's velocity along the impact direction changes sign (nan: never)"});
  }
  return metrics;
}

// The points of a body for the metrics: its particles, or the nodes of an FE body. `intact`: the
// unfailed particles, the nodes of active elements.
struct BodyPoints {
  std::span<const double> position, initial, velocity, mass;
  std::vector<std::uint8_t> all, intact;
  std::vector<double> half_spacing;  // per point: how close to a face counts as on it
};

BodyPoints points_of(Simulation& sim, int body) {
  BodyPoints points;
  const deck::Model& model = sim.model();
  if (model.bodies[body].method == deck::Method::Fem) {
    FemDomain& fem = *sim.fem();
    const fem::NodeSet& n = fem.nodes();
    points.position = n.f64(n.col.position).first(3 * n.n_owned);
    points.initial = n.f64(n.col.initial_position).first(3 * n.n_owned);
    points.velocity = fem.velocity_at_step();
    points.mass = n.f64(n.col.mass).first(n.n_owned);
    const auto b = n.i32(n.col.body);
    points.intact = fem.intact_nodes();
    points.all.resize(n.n_owned);
    for (std::size_t i = 0; i < n.n_owned; ++i) {
      points.all[i] = b[i] == body;
      points.intact[i] = points.intact[i] && points.all[i];
    }
    // Nodes lie on the faces themselves: a tenth of an element is only round-off room.
    points.half_spacing.assign(n.n_owned, 0.1 * model.bodies[body].spacing);
    return points;
  }
  const sph::ParticleSet& p = sim.particles();
  points.position = p.f64(p.col.position).first(3 * p.n_owned);
  points.initial = p.f64(p.col.initial_position).first(3 * p.n_owned);
  points.velocity = sim.velocity_at_step();
  points.mass = p.f64(p.col.mass).first(p.n_owned);
  const auto b = p.i32(p.col.body);
  const auto failed = p.u8(p.col.failed);
  const auto spacing = p.f64(p.col.spacing);
  points.all.resize(p.n_owned);
  points.intact.resize(p.n_owned);
  points.half_spacing.resize(p.n_owned);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    points.all[i] = b[i] == body;
    points.intact[i] = points.all[i] && !failed[i];
    points.half_spacing[i] = 0.5 * std::max(spacing[i], model.bodies[body].spacing);
  }
  return points;
}

double dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
double norm(const Vec3& a) { return std::sqrt(dot(a, a)); }

// The pieces of a body at the end, numbered 1.. by decreasing mass: the fragments of an SPH body
// (its particles clustered on their own, [fragments] settings or connectivity), the sets of active
// elements joined by shared nodes of an FE body (FemDomain::pieces). Per point of points_of().
struct BodyPieces {
  analysis::FragmentResult found;
  double eps = std::numeric_limits<double>::quiet_NaN();  // the SPH clustering's link distance
};

BodyPieces pieces_of(Simulation& sim, int body) {
  const deck::Model& model = sim.model();
  BodyPieces pieces;
  if (model.bodies[body].method == deck::Method::Fem) {
    pieces.found = sim.fem()->pieces(body);
    return pieces;
  }
  const deck::FragmentSettings clustering = model.fragments.value_or(deck::FragmentSettings{});
  DetectedFragments detected = detect_fragments(sim, clustering, {body});
  pieces.found = std::move(detected.result);
  pieces.eps = detected.eps;
  return pieces;
}

// What the perforation test needs of the impactor's largest piece.
struct LeadingPiece {
  bool any = false;
  double leading_end = 0.0;      // largest x . d
  double normal_velocity = 0.0;  // v . d
};

// The impactor's largest remaining piece.
std::vector<Metric> impactor_metrics(Simulation& sim, LeadingPiece& lead) {
  const deck::Model& model = sim.model();
  const deck::MetricsSettings& m = model.metrics;
  const Vec3 d = *m.direction;
  const BodyPoints points = points_of(sim, m.impactor);
  const BodyPieces pieces = pieces_of(sim, m.impactor);
  std::vector<std::uint8_t> largest(points.all.size());
  for (std::size_t i = 0; i < largest.size(); ++i) largest[i] = pieces.found.fragment[i] == 1;
  const analysis::RigidMotion piece =
      analysis::rigid_motion(points.position, points.velocity, points.mass, largest, sim.comm());
  const auto initial_extent = analysis::extent_along(points.initial, points.all, d, sim.comm());
  const auto final_extent = analysis::extent_along(points.position, largest, d, sim.comm());
  double impactor_mass = 0.0;
  for (std::size_t i = 0; i < points.all.size(); ++i) impactor_mass += points.all[i] ? points.mass[i] : 0.0;
  MPI_Allreduce(MPI_IN_PLACE, &impactor_mass, 1, MPI_DOUBLE, MPI_SUM, sim.comm());
  const double degrees = 180.0 / std::numbers::pi;
  const bool any = piece.particles > 0;
  lead = {any, final_extent[1], dot(piece.velocity, d)};
  const double nan = std::numeric_limits<double>::quiet_NaN();
  return {
      {"release_velocity", any ? -dot(piece.velocity, d) : nan, "m/s",
       "velocity of the impactor's largest fragment against the impact direction (rebound > 0)"},
      {"length_reduction", any ? (initial_extent[1] - initial_extent[0]) - (final_extent[1] - final_extent[0]) : nan,
       "m", "initial length of the impactor along the impact direction minus that of its largest fragment"},
      {"largest_fragment_mass", piece.mass, "kg", "mass of the impactor's largest fragment"},
      {"largest_fragment_mass_fraction", impactor_mass > 0.0 ? piece.mass / impactor_mass : nan, "1",
       "its share of the impactor's mass"},
      {"residual_velocity", any ? norm(piece.velocity) : nan, "m/s", "speed of the impactor's largest fragment"},
      {"deflection_angle", any ? degrees * analysis::angle_to(piece.velocity, d) : nan, "deg",
       "angle between its velocity and the impact direction"},
      {"rotation_rate", any ? norm(piece.angular_velocity) : nan, "rad/s", "its angular speed |I^-1 L|"},
      {"fragment_eps", pieces.eps, "m",
       "link distance of the clustering that found it (nan: an FE impactor, whose pieces are joined by elements)"},
  };
}

// Crater and bulge of the target from the displacements of its intact particles (or nodes) that
// started on its impacted (front) and opposite (rear) faces.
std::vector<Metric> crater_metrics(Simulation& sim, const BodyPoints& points) {
  const Vec3 d = *sim.model().metrics.direction;
  const auto extent = analysis::extent_along(points.initial, points.all, d, sim.comm());
  double depth[2] = {-std::numeric_limits<double>::infinity(), -std::numeric_limits<double>::infinity()};
  for (std::size_t i = 0; i < points.all.size(); ++i) {
    if (!points.intact[i]) continue;
    const Vec3 x0{points.initial[3 * i], points.initial[3 * i + 1], points.initial[3 * i + 2]};
    const double s0 = dot(x0, d);
    const double u = dot({points.position[3 * i] - x0[0], points.position[3 * i + 1] - x0[1],
                          points.position[3 * i + 2] - x0[2]},
                         d);
    if (s0 <= extent[0] + points.half_spacing[i]) depth[0] = std::max(depth[0], u);
    if (s0 >= extent[1] - points.half_spacing[i]) depth[1] = std::max(depth[1], u);
  }
  MPI_Allreduce(MPI_IN_PLACE, depth, 2, MPI_DOUBLE, MPI_MAX, sim.comm());
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double crater = std::isfinite(depth[0]) ? depth[0] : nan, bulge = std::isfinite(depth[1]) ? depth[1] : nan;
  return {
      {"crater_depth", crater, "m", "largest displacement along the impact direction of the target's front face"},
      {"bulge", bulge, "m", "largest displacement along the impact direction of its rear face (plate bending)"},
      {"depth_of_penetration", crater - bulge, "m", "crater depth minus bulge (STANAG, thesis 2.1)"},
  };
}

// Perforation of the target (docs/output.md "metrics.csv"). Its pieces: the largest is the plate
// (the main piece); the plug is the heaviest other piece that moves along d faster than the plate.
// Something has gone through when the plug's centre of mass, or the leading end of the impactor's
// largest piece moving along d faster than the plate, lies beyond the plate's farthest point
// along d. Only the heaviest kMaxPieces pieces are looked at: a plug lighter than those is debris.
std::vector<Metric> perforation_metrics(Simulation& sim, const BodyPoints& points, const LeadingPiece& lead) {
  constexpr std::int64_t kMaxPieces = 64;
  const deck::Model& model = sim.model();
  const Vec3 d = *model.metrics.direction;
  const BodyPieces pieces = pieces_of(sim, model.metrics.target);
  const analysis::FragmentResult& found = pieces.found;
  const std::int64_t count = std::min(found.fragments, kMaxPieces);
  const double nan = std::numeric_limits<double>::quiet_NaN();
  if (count == 0)
    return {{"target_pieces", 0.0, "1", "pieces of the target (nothing of it is left)"},
            {"plug_mass", nan, "kg", "mass of the plug"},
            {"plug_velocity", nan, "m/s", "its velocity along the impact direction"},
            {"perforated", nan, "1", "1: something went through the target"}};
  // Mass, centre and velocity from the table (rank 0, exact on any partition); the plate's
  // farthest point over its points.
  std::vector<double> row(static_cast<std::size_t>(5 * count), 0.0);  // mass, x . d, v . d, ...
  int rank = 0;
  MPI_Comm_rank(sim.comm(), &rank);
  if (rank == 0)
    for (std::int64_t k = 0; k < count; ++k) {
      const analysis::FragmentRow& f = found.table[static_cast<std::size_t>(k)];
      row[5 * k] = f.mass;
      row[5 * k + 1] = dot({f.x, f.y, f.z}, d);
      row[5 * k + 2] = dot({f.vx, f.vy, f.vz}, d);
    }
  MPI_Bcast(row.data(), static_cast<int>(row.size()), MPI_DOUBLE, 0, sim.comm());
  double farthest = -std::numeric_limits<double>::infinity();
  for (std::size_t i = 0; i < points.all.size(); ++i)
    if (found.fragment[i] == 1)
      farthest = std::max(farthest, dot({points.position[3 * i], points.position[3 * i + 1], points.position[3 * i + 2]}, d));
  MPI_Allreduce(MPI_IN_PLACE, &farthest, 1, MPI_DOUBLE, MPI_MAX, sim.comm());
  const double plate_velocity = row[2];
  std::int64_t plug = -1;
  for (std::int64_t k = 1; k < count && plug < 0; ++k)
    if (row[5 * k + 2] > plate_velocity) plug = k;
  const bool plug_through = plug >= 0 && row[5 * plug + 1] > farthest;
  const bool impactor_through = lead.any && lead.normal_velocity > plate_velocity && lead.leading_end > farthest;
  return {
      {"target_pieces", static_cast<double>(found.fragments), "1",
       "pieces of the target: its fragments (SPH) or sets of active elements joined by nodes (FE)"},
      {"plug_mass", plug >= 0 ? row[5 * plug] : nan, "kg",
       "mass of the plug: the heaviest piece but the plate's largest that moves along the impact direction faster than it"},
      {"plug_velocity", plug >= 0 ? row[5 * plug + 2] : nan, "m/s", "the plug's velocity along the impact direction"},
      {"perforated", plug_through || impactor_through ? 1.0 : 0.0, "1",
       "1: the plug's centre or the impactor's leading end (moving on) lies beyond the plate's farthest point"},
  };
}

void write_csv(const std::string& path, const std::vector<Metric>& metrics) {
  std::ofstream out(path, std::ios::trunc);
  out << "metric,value,unit,meaning\n";
  char number[32];
  for (const Metric& metric : metrics) {
    std::snprintf(number, sizeof number, "%.10e", metric.value);
    out << metric.name << ',' << number << ',' << metric.unit << ",\"" << metric.meaning << "\"\n";
  }
  out.close();
  if (!out) throw WriteError("cannot write " + path + errno_cause());
}

}  // namespace

void write_impact_metrics(Simulation& sim, const std::string& history, const std::string& path) {
  ScopedPhase phase(Phase::Metrics);
  int rank = 0;
  MPI_Comm_rank(sim.comm(), &rank);
  const deck::Model& model = sim.model();
  std::vector<Metric> metrics;
  if (rank == 0) metrics = history_metrics(model, history);
  LeadingPiece lead;
  if (model.metrics.impactor >= 0)
    for (Metric& metric : impactor_metrics(sim, lead)) metrics.push_back(std::move(metric));
  if (model.metrics.target >= 0) {
    const BodyPoints target = points_of(sim, model.metrics.target);
    for (Metric& metric : crater_metrics(sim, target)) metrics.push_back(std::move(metric));
    for (Metric& metric : perforation_metrics(sim, target, lead)) metrics.push_back(std::move(metric));
  }
  write_on_root(sim.comm(), [&] { write_csv(path, metrics); });
}

}  // namespace hvi::driver
