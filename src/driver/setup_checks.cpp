#include "hvi/driver/setup_checks.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <functional>

#include "hvi/core/error.hpp"
#include "hvi/core/format.hpp"
#include "hvi/fem/element_setup.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace hvi::driver {

namespace {

std::string where(const SourceLocation& at) {
  return at.line > 0 ? at.file + ":" + std::to_string(at.line) + ": " : std::string();
}

// Millimetres, the size an analyst reads an overlap in.
std::string mm(double metres) { return format("%.3g mm", 1e3 * metres); }

std::string plural(std::int64_t n, const char* one, const char* many) {
  return std::to_string(n) + " " + (n == 1 ? one : many);
}

// The counts of one region over this rank's owned particles, nodes and elements.
RegionCount count_region(const Simulation& sim, int body_index, const std::optional<deck::Shape>& region) {
  RegionCount n;
  const sph::ParticleSet& p = sim.particles();
  const auto x0 = p.f64(p.col.initial_position);
  const auto body = p.i32(p.col.body);
  for (std::size_t i = 0; i < p.n_owned; ++i)
    if (body[i] == body_index && geometry::in_region(region, &x0[3 * i])) ++n.particles;
  if (const FemDomain* fem = sim.fem()) {
    const fem::NodeSet& nodes = fem->nodes();
    const auto y0 = nodes.f64(nodes.col.initial_position);
    const auto node_body = nodes.i32(nodes.col.body);
    for (std::size_t k = 0; k < nodes.n_owned; ++k)
      if (node_body[k] == body_index && geometry::in_region(region, &y0[3 * k])) ++n.nodes;
    const fem::ElementSet& elements = fem->elements();
    const auto element_body = elements.i32(elements.col.body);
    for (std::size_t e = 0; e < elements.n_owned; ++e) {
      if (element_body[e] != body_index) continue;
      const fem::HexVectors c = fem::element_corners(elements, y0, e);
      double centroid[3] = {0, 0, 0};
      for (int I = 0; I < 8; ++I) {
        centroid[0] += c.x[I] / 8;
        centroid[1] += c.y[I] / 8;
        centroid[2] += c.z[I] / 8;
      }
      if (geometry::in_region(region, centroid)) ++n.elements;
    }
  }
  return n;
}

void sum_counts(std::vector<RegionCount>& counts, MPI_Comm comm) {
  std::vector<long long> flat;
  for (const RegionCount& c : counts) flat.insert(flat.end(), {c.particles, c.nodes, c.elements});
  MPI_Allreduce(MPI_IN_PLACE, flat.data(), static_cast<int>(flat.size()), MPI_LONG_LONG, MPI_SUM, comm);
  for (std::size_t k = 0; k < counts.size(); ++k) counts[k] = {flat[3 * k], flat[3 * k + 1], flat[3 * k + 2]};
}

// A point behind a wall by more than this fraction of its body's spacing (a node meshed on the
// wall sits on it to round-off).
constexpr double kBehindWallNoise = 1e-6;

// Per (wall, body): the owned particles and nodes behind the wall, and the deepest.
std::vector<WallPenetration> find_items_behind_walls(const Simulation& sim) {
  const deck::Model& model = sim.model();
  const std::size_t walls = model.walls.size(), bodies = model.bodies.size();
  std::vector<long long> count(2 * walls * bodies, 0);
  std::vector<double> depth(walls * bodies, 0.0);
  const auto visit = [&](int b, const double* x, bool node) {
    for (std::size_t w = 0; w < walls; ++w) {
      const deck::Wall& wall = model.walls[w];
      double d = 0.0;
      for (int c = 0; c < 3; ++c) d += (x[c] - wall.point[c]) * wall.normal[c];
      if (d >= -kBehindWallNoise * model.bodies[b].spacing) continue;
      count[2 * (w * bodies + b) + (node ? 1 : 0)] += 1;
      depth[w * bodies + b] = std::max(depth[w * bodies + b], -d);
    }
  };
  const sph::ParticleSet& p = sim.particles();
  const auto x = p.f64(p.col.position);
  const auto body = p.i32(p.col.body);
  for (std::size_t i = 0; i < p.n_owned; ++i) visit(body[i], &x[3 * i], false);
  if (const FemDomain* fem = sim.fem()) {
    const fem::NodeSet& nodes = fem->nodes();
    const auto y = nodes.f64(nodes.col.position);
    const auto node_body = nodes.i32(nodes.col.body);
    for (std::size_t k = 0; k < nodes.n_owned; ++k) visit(node_body[k], &y[3 * k], true);
  }
  MPI_Allreduce(MPI_IN_PLACE, count.data(), static_cast<int>(count.size()), MPI_LONG_LONG, MPI_SUM, sim.comm());
  MPI_Allreduce(MPI_IN_PLACE, depth.data(), static_cast<int>(depth.size()), MPI_DOUBLE, MPI_MAX, sim.comm());
  std::vector<WallPenetration> found;
  for (std::size_t w = 0; w < walls; ++w)
    for (std::size_t b = 0; b < bodies; ++b) {
      const std::size_t k = w * bodies + b;
      if (count[2 * k] + count[2 * k + 1] > 0)
        found.push_back({static_cast<int>(w), static_cast<int>(b), count[2 * k], count[2 * k + 1], depth[k]});
    }
  return found;
}

std::vector<std::array<double, 6>> body_extents(const Simulation& sim) {
  const std::size_t bodies = sim.model().bodies.size();
  // min x, y, z then -max x, y, z, so that one MIN reduction takes both.
  std::vector<double> box(6 * bodies, HUGE_VAL);
  const auto take = [&](int b, const double* x) {
    for (int c = 0; c < 3; ++c) {
      box[6 * b + c] = std::min(box[6 * b + c], x[c]);
      box[6 * b + 3 + c] = std::min(box[6 * b + 3 + c], -x[c]);
    }
  };
  const sph::ParticleSet& p = sim.particles();
  const auto x0 = p.f64(p.col.initial_position);
  const auto body = p.i32(p.col.body);
  for (std::size_t i = 0; i < p.n_owned; ++i) take(body[i], &x0[3 * i]);
  if (const FemDomain* fem = sim.fem()) {
    const fem::NodeSet& nodes = fem->nodes();
    const auto y0 = nodes.f64(nodes.col.initial_position);
    const auto node_body = nodes.i32(nodes.col.body);
    for (std::size_t k = 0; k < nodes.n_owned; ++k) take(node_body[k], &y0[3 * k]);
  }
  MPI_Allreduce(MPI_IN_PLACE, box.data(), static_cast<int>(box.size()), MPI_DOUBLE, MPI_MIN, sim.comm());
  std::vector<std::array<double, 6>> extent(bodies);
  for (std::size_t b = 0; b < bodies; ++b)
    for (int c = 0; c < 3; ++c) {
      extent[b][c] = box[6 * b + c];
      extent[b][3 + c] = -box[6 * b + 3 + c];
    }
  return extent;
}

std::string box_text(const std::array<double, 6>& box) {
  return format("[%g, %g, %g] to [%g, %g, %g] m", box[0], box[1], box[2], box[3], box[4], box[5]);
}

std::string counts_text(const RegionCount& n, bool with_elements) {
  std::string text = plural(n.particles, "particle", "particles") + ", " + plural(n.nodes, "node", "nodes");
  if (with_elements) text += ", " + plural(n.elements, "element", "elements");
  return text;
}

std::string pair_text(const deck::Model& model, const deck::ContactPair& pair) {
  return "'" + model.bodies[pair.first].name + "' and '" + model.bodies[pair.second].name + "'";
}

bool same_place(const SourceLocation& a, const SourceLocation& b) {
  return a.line > 0 && a.file == b.file && a.line == b.line && a.column == b.column;
}

// An entry that names a hybrid plate stands for one entry per part (the parser's expansion, all
// with the entry's location): the entry is empty when all of its parts' regions are.
template <class Entry>
void check_regions(const deck::Model& model, const std::vector<Entry>& entries, const std::vector<RegionCount>& counts,
                   const std::vector<std::array<double, 6>>& extent, const char* section, const char* consequence,
                   const std::function<void(const SourceLocation&, const std::string&)>& error) {
  for (std::size_t k = 0; k < entries.size(); ++k) {
    std::int64_t items = 0;
    std::vector<int> bodies;
    bool reported_before = false;
    for (std::size_t j = 0; j < entries.size(); ++j) {
      if (j != k && !same_place(entries[j].where, entries[k].where)) continue;
      if (j < k) reported_before = true;
      items += counts[j].items();
      bodies.push_back(entries[j].body);
    }
    if (items > 0 || reported_before) continue;
    std::string name = model.bodies[entries[k].body].name, spans;
    for (const deck::HybridPlate& hybrid : model.hybrids)
      if (bodies.size() == 2 && (bodies[0] == hybrid.core || bodies[0] == hybrid.ring)) name = hybrid.name;
    for (const int b : bodies)
      spans += (spans.empty() ? "" : ", ") + (bodies.size() > 1 ? model.bodies[b].name + " " : "") + box_text(extent[b]);
    error(entries[k].where, std::string(section) + " region holds no node or particle of body '" + name +
                                "' (it spans " + spans + ")" + consequence);
  }
}

}  // namespace

SetupReport inspect_setup(const Simulation& sim) {
  const deck::Model& model = sim.model();
  SetupReport report;
  for (const deck::Boundary& bc : model.boundaries) report.boundaries.push_back(count_region(sim, bc.body, bc.region));
  for (const deck::Initial& init : model.initials) report.initials.push_back(count_region(sim, init.body, init.region));
  sum_counts(report.boundaries, sim.comm());
  sum_counts(report.initials, sim.comm());
  report.behind_walls = find_items_behind_walls(sim);
  report.pairs = sim.contact_pairs();
  report.overlaps = sim.initial_penetrations();
  report.extent = body_extents(sim);
  const StepLimits& limits = sim.step_limits();
  report.step_limit = std::min({limits.particles, limits.elements, limits.coupling});
  return report;
}

std::vector<std::string> describe_setup(const deck::Model& model, const SetupReport& report) {
  std::vector<std::string> lines;
  for (std::size_t k = 0; k < report.boundaries.size(); ++k) {
    const deck::Boundary& bc = model.boundaries[k];
    std::string fixed;
    for (int c = 0; c < 3; ++c)
      if (bc.fix[c]) fixed += fixed.empty() ? std::string(1, "xyz"[c]) : std::string(",") + "xyz"[c];
    lines.push_back("  boundary " + std::to_string(k + 1) + " (" + model.bodies[bc.body].name + ", fix " + fixed +
                    (bc.region ? ", region" : ", whole body") + "): " + counts_text(report.boundaries[k], false));
  }
  for (std::size_t k = 0; k < report.initials.size(); ++k) {
    const deck::Initial& init = model.initials[k];
    lines.push_back("  initial " + std::to_string(k + 1) + " (" + model.bodies[init.body].name +
                    (init.region ? ", region" : ", whole body") + "): " + counts_text(report.initials[k], true));
  }
  for (const WallPenetration& behind : report.behind_walls)
    lines.push_back(format("  wall %d: %lld particles and %lld nodes of %s behind it, up to %s deep", behind.wall,
                           static_cast<long long>(behind.particles), static_cast<long long>(behind.nodes),
                           model.bodies[behind.body].name.c_str(), mm(behind.depth).c_str()));
  for (std::size_t k = 0; k < report.overlaps.size(); ++k)
    if (report.overlaps[k].count > 0)
      lines.push_back("  overlap at t = 0: " + pair_text(model, report.pairs[k]) + ", " +
                      plural(report.overlaps[k].count, "item", "items") + " inside the other body, the deepest " +
                      mm(report.overlaps[k].depth) +
                      (report.pairs[k].allow_initial_penetration ? " (allowed by the deck)" : ""));
  for (std::size_t k = 0; k < report.overlaps.size(); ++k)
    if (report.overlaps[k].close > 0)
      lines.push_back(format("  close at t = 0: %s, %s within the contact distance (%g x %s) of the other body; "
                             "each one's distance is capped at half its t = 0 gap, so they start without force",
                             pair_text(model, report.pairs[k]).c_str(),
                             plural(report.overlaps[k].close, "particle", "particles").c_str(),
                             report.pairs[k].contact_distance,
                             report.pairs[k].distance_basis == deck::DistanceBasis::Spacing ? "spacing" : "smoothing length"));
  return lines;
}

std::vector<std::string> unit_warnings(const deck::Model& model, const SetupReport& report) {
  std::vector<std::string> warnings;
  // What solids have (kg/m^3, Pa): lithium 534 to osmium 22 590; polymers' 0.1 GPa to diamond's 500.
  constexpr double kSolidDensity[2] = {300.0, 25000.0};
  constexpr double kShearModulus[2] = {1e7, 1e12};
  constexpr double kYieldStress[2] = {1e5, 1e11};
  const auto outside = [](double x, const double (&range)[2]) { return x > 0.0 && (x < range[0] || x > range[1]); };
  for (const deck::Material& m : model.materials) {
    const std::string who = where(m.where) + "warning: material '" + m.name + "'";
    const bool solid = m.strength.kind != deck::StrengthKind::None;
    if (solid && outside(m.density, kSolidDensity))
      warnings.push_back(who + format(": density %g kg/m^3 is not a solid's (300-25000 kg/m^3); "
                                      "in g/cm^3 it would be 1000 times smaller, in t/mm^3 or kg/mm^3 1e12 or 1e9 "
                                      "times: hvi reads SI units",
                                      m.density));
    if (solid && outside(m.shear_modulus, kShearModulus))
      warnings.push_back(who + format(": shear modulus %g Pa is not a solid's (1e7-1e12 Pa); GPa or MPa "
                                      "typed as Pa? hvi reads SI units",
                                      m.shear_modulus));
    const double yield = m.strength.kind == deck::StrengthKind::JohnsonCook ||
                                 m.strength.kind == deck::StrengthKind::CowperSymonds
                             ? m.strength.A
                             : m.strength.yield_stress;
    if (solid && outside(yield, kYieldStress))
      warnings.push_back(who + format(": yield stress %g Pa is outside 1e5-1e11 Pa; MPa typed as Pa? "
                                      "hvi reads SI units",
                                      yield));
  }
  for (std::size_t b = 0; b < model.bodies.size() && b < report.extent.size(); ++b) {
    const deck::Body& body = model.bodies[b];
    const std::array<double, 6>& box = report.extent[b];
    const double size = std::max({box[3] - box[0], box[4] - box[1], box[5] - box[2]});
    if (!std::isfinite(size)) continue;
    const std::string who = where(body.where) + "warning: body '" + body.name + "'";
    if (body.shape.kind == deck::ShapeKind::MeshFile && size > 1.0)
      warnings.push_back(who + format(": its mesh file spans %g m; if its coordinates are millimetres, give the "
                                      "shape scale = 1e-3",
                                      size));
    else if (size > 10.0)
      warnings.push_back(who + format(": it spans %g m; hvi reads lengths in metres", size));
  }
  // An end time in ms or us typed as seconds: more steps than any run takes (a billion steps is
  // days on a cluster); max_steps bounds a run that is meant to stop early.
  constexpr double kMostSteps = 1e9;
  const double steps = model.run.end_time / report.step_limit;
  if (std::isfinite(steps) && steps > kMostSteps && !(model.run.max_steps && *model.run.max_steps <= kMostSteps))
    warnings.push_back(format("warning: [run] end_time %g s is about %.2g steps at the t = 0 step limit %.3g s; "
                              "a time in ms or us typed as seconds? hvi reads SI units",
                              model.run.end_time, steps, report.step_limit));
  return warnings;
}

void enforce_setup(const deck::Model& model, const SetupReport& report) {
  std::vector<std::string> errors;
  const auto error = [&](const SourceLocation& at, const std::string& text) { errors.push_back(where(at) + text); };
  check_regions(model, model.boundaries, report.boundaries, report.extent, "[[boundary]]",
                ": the constraint would act on nothing", error);
  check_regions(model, model.initials, report.initials, report.extent, "[[initial]]", "", error);
  for (const WallPenetration& behind : report.behind_walls) {
    const deck::Wall& wall = model.walls[behind.wall];
    if (wall.allow_initial_penetration) continue;
    error(wall.where,
          format("[[wall]] (point [%g, %g, %g], normal [%g, %g, %g]): ", wall.point[0], wall.point[1], wall.point[2],
                 wall.normal[0], wall.normal[1], wall.normal[2]) +
              plural(behind.particles, "particle", "particles") + " and " + plural(behind.nodes, "node", "nodes") +
              " of body '" + model.bodies[behind.body].name + "' are behind the wall at t = 0, up to " +
              mm(behind.depth) +
              " deep; the normal points into the side the bodies stay on (is it flipped?). Set "
              "allow_initial_penetration = true in the [[wall]] if this is intended");
  }
  for (std::size_t k = 0; k < report.overlaps.size(); ++k) {
    const deck::ContactPair& pair = report.pairs[k];
    if (report.overlaps[k].count == 0 || pair.allow_initial_penetration) continue;
    const bool particles = pair.particles_only;
    const SourceLocation at = pair.where.line > 0 ? pair.where : model.bodies[pair.second].where;
    error(at, "bodies " + pair_text(model, pair) + " overlap at t = 0: " +
                  plural(report.overlaps[k].count, particles ? "particle" : "item", particles ? "particles" : "items") +
                  (particles ? " inside the other body (its kernel sum of volume above 1/2)"
                             : " behind the other body's faces") +
                  ", the deepest " + mm(report.overlaps[k].depth) +
                  (particles ? " (read as about a spacing where deeper)" : " (an item more than an element behind a face is not seen)") +
                  ". Move them apart, or set allow_initial_penetration = true in a [[contact]] entry for the pair if "
                  "this is intended");
  }
  if (errors.empty()) return;
  std::string message = "the model is not set up right (" + plural(static_cast<std::int64_t>(errors.size()), "problem", "problems") + "):";
  for (const std::string& e : errors) message += "\n  " + e;
  throw InputError(message);
}

}  // namespace hvi::driver
