#include "hvi/driver/summary.hpp"

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hvi/core/log.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace hvi::driver {

namespace {

std::string format(const char* pattern, auto... values) {
  char line[512];
  std::snprintf(line, sizeof line, pattern, values...);
  return line;
}

const char* method_name(deck::Method m) { return m == deck::Method::Sph ? "sph" : "fem"; }
const char* distribution_name(deck::Distribution d) {
  return d == deck::Distribution::Lattice ? "lattice" : "cylindrical";
}

std::string number(double x) { return format("%g", x); }

}  // namespace

std::string describe_contact(const deck::Model& model, const deck::ContactPair& pair) {
  std::string text = "contact " + model.bodies[pair.first].name +
                     (pair.first == pair.second ? " (self)" : " / " + model.bodies[pair.second].name) + ": ";
  switch (pair.kind) {
    case deck::ContactKind::Penalty:
      text += (pair.particles_only ? "particle penalty, distance " + number(pair.contact_distance) +
                                         (pair.distance_basis == deck::DistanceBasis::Spacing ? " x spacing"
                                                                                              : " x h") +
                                         ", scale "
                                   : "penalty, scale ") +
              number(pair.penalty_scale) + ", damping " + number(pair.damping) + ", friction " + number(pair.friction);
      break;
    case deck::ContactKind::Kernel:
      text += "kernel (the SPH sums join the bodies: no release)";
      break;
    case deck::ContactKind::Tied:
      text += "tied with offset" + (pair.tie_tolerance ? ", tolerance " + number(*pair.tie_tolerance) + " m"
                                                       : std::string(", tolerance: the particle spacing"));
      break;
    case deck::ContactKind::None:
      text += "off";
      break;
  }
  return text + (pair.where.line > 0 ? "" : " (default)");
}

void print_model_summary(const deck::Model& model, const Simulation& sim) {
  const sph::ParticleSet& p = sim.particles();
  const std::size_t bodies = model.bodies.size();
  // Per body: count, mass, momentum (3), kinetic energy.
  std::vector<double> local(6 * bodies, 0.0), global(6 * bodies, 0.0);
  const auto body = p.i32(p.col.body);
  const auto mass = p.f64(p.col.mass);
  const auto v = p.f64(p.col.velocity);
  for (std::size_t i = 0; i < p.n_owned; ++i) {
    double* b = &local[6 * body[i]];
    b[0] += 1.0;
    b[1] += mass[i];
    for (int c = 0; c < 3; ++c) b[2 + c] += mass[i] * v[3 * i + c];
    b[5] += 0.5 * mass[i] * (v[3 * i] * v[3 * i] + v[3 * i + 1] * v[3 * i + 1] + v[3 * i + 2] * v[3 * i + 2]);
  }
  // FE bodies: their elements are counted, their nodes carry the mass and momentum.
  if (const FemDomain* fem = sim.fem()) {
    const fem::NodeSet& nodes = fem->nodes();
    const auto node_body = nodes.i32(nodes.col.body);
    const auto node_mass = nodes.f64(nodes.col.mass), node_v = nodes.f64(nodes.col.velocity);
    for (std::size_t i = 0; i < nodes.n_owned; ++i) {
      double* b = &local[6 * node_body[i]];
      const double* vi = &node_v[3 * i];
      b[1] += node_mass[i];
      for (int c = 0; c < 3; ++c) b[2 + c] += node_mass[i] * vi[c];
      b[5] += 0.5 * node_mass[i] * (vi[0] * vi[0] + vi[1] * vi[1] + vi[2] * vi[2]);
    }
    const auto element_body = fem->elements().i32(fem->elements().col.body);
    for (std::size_t e = 0; e < fem->elements().n_owned; ++e) local[6 * element_body[e]] += 1.0;
  }
  MPI_Allreduce(local.data(), global.data(), static_cast<int>(local.size()), MPI_DOUBLE, MPI_SUM, sim.comm());
  const double dt = sim.estimate_time_step(true);

  log_info("deck: " + model.deck_path + (model.title.empty() ? "" : "  (" + model.title + ")"));
  log_info(format("materials: %zu, bodies: %zu, walls: %zu, boundary conditions: %zu, initial conditions: %zu",
                  model.materials.size(), bodies, model.walls.size(), model.boundaries.size(), model.initials.size()));
  double total[6] = {0, 0, 0, 0, 0, 0}, elements = 0;
  for (std::size_t b = 0; b < bodies; ++b) {
    const deck::Body& body_deck = model.bodies[b];
    const double* g = &global[6 * b];
    const double expected = model.materials[body_deck.material].density * geometry::shape_volume(body_deck.shape);
    const bool fe = body_deck.method == deck::Method::Fem;
    log_info(format("  body %-12s %s/%s  material %-14s %-9s %9.0f  mass %.6e kg (shape %+.2f%%)  "
                    "momentum [%.4e %.4e %.4e] kg m/s",
                    body_deck.name.c_str(), method_name(body_deck.method),
                    fe ? "hex8" : distribution_name(body_deck.distribution),
                    model.materials[body_deck.material].name.c_str(), fe ? "elements" : "particles", g[0], g[1],
                    expected > 0 ? 100.0 * (g[1] / expected - 1.0) : 0.0, g[2], g[3], g[4]));
    for (int k = 0; k < 6; ++k) total[k] += g[k];
    if (fe) {
      elements += g[0];
      total[0] -= g[0];
    }
  }
  log_info(format("total: %.0f particles, %.0f elements, mass %.6e kg, momentum [%.4e %.4e %.4e] kg m/s, "
                  "kinetic energy %.6e J",
                  total[0], elements, total[1], total[2], total[3], total[4], total[5]));
  log_info(format("estimated time step %.3e s (cfl %.2f SPH, %.2f FE): about %.0f steps to end_time %.3e s", dt,
                  model.effective_cfl(), model.fem_cfl(), std::ceil(model.run.end_time / dt), model.run.end_time));
  for (const deck::HybridPlate& hybrid : model.hybrids)
    log_info(format("  hybrid plate %s: SPH core %s (radius %g m through the plate) tied to FE ring %s (plate_with_hole)",
                    hybrid.name.c_str(), model.bodies[hybrid.core].name.c_str(),
                    model.bodies[hybrid.core].shape.radius, model.bodies[hybrid.ring].name.c_str()));
  for (const deck::ContactPair& pair : model.contacts) log_info("  " + describe_contact(model, pair));
  log_info("output folder: " + model.output.dir);
}

}  // namespace hvi::driver
