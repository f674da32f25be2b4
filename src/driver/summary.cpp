#include "hvi/driver/summary.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "hvi/core/format.hpp"
#include "hvi/core/log.hpp"
#include "hvi/geometry/particles_from_shape.hpp"
#include "hvi/material/material_point.hpp"

namespace hvi::driver {

namespace {

const char* method_name(deck::Method m) { return m == deck::Method::Sph ? "sph" : "fem"; }
const char* distribution_name(deck::Distribution d) {
  return d == deck::Distribution::Lattice ? "lattice" : "cylindrical";
}

std::string number(double x) { return format("%g", x); }

const char* eos_name(deck::EosKind k) {
  switch (k) {
    case deck::EosKind::Linear: return "linear";
    case deck::EosKind::IdealGas: return "ideal_gas";
    case deck::EosKind::MieGruneisen: return "mie_gruneisen";
    case deck::EosKind::Jwl: return "jwl";
  }
  return "?";
}

const char* strength_name(deck::StrengthKind k) {
  switch (k) {
    case deck::StrengthKind::None: return "none (fluid)";
    case deck::StrengthKind::Elastic: return "elastic";
    case deck::StrengthKind::LinearHardening: return "linear_hardening";
    case deck::StrengthKind::JohnsonCook: return "johnson_cook";
    case deck::StrengthKind::CowperSymonds: return "cowper_symonds";
    case deck::StrengthKind::RusinekKlepaczko: return "rusinek_klepaczko";
  }
  return "?";
}

const char* damage_name(deck::DamageKind k) {
  switch (k) {
    case deck::DamageKind::None: return "none";
    case deck::DamageKind::JohnsonCook: return "johnson_cook";
    case deck::DamageKind::Lemaitre: return "lemaitre";
    case deck::DamageKind::Rittel: return "rittel";
    case deck::DamageKind::CockcroftLatham: return "cockcroft_latham";
    case deck::DamageKind::HosfordCoulomb: return "hosford_coulomb";
  }
  return "?";
}

const char* element_name(deck::ElementKind k) {
  switch (k) {
    case deck::ElementKind::OnePoint: return "one_point";
    case deck::ElementKind::BBar: return "bbar";
    case deck::ElementKind::AssumedStrain: return "assumed_strain";
  }
  return "?";
}

// The material's constants an analyst checks first (LS-DYNA's d3hsp material block): density, wave
// speeds at the reference state, the models, and the initial yield stress.
std::string describe_material(const deck::Material& m) {
  const material::MaterialModel model = material::MaterialModel::from_deck(m);
  const double c_long = material::longitudinal_sound_speed(model, m.density, 0.0);
  const double c_shear = m.shear_modulus > 0.0 ? std::sqrt(m.shear_modulus / m.density) : 0.0;
  const double yield = m.strength.kind == deck::StrengthKind::JohnsonCook || m.strength.kind == deck::StrengthKind::CowperSymonds
                           ? m.strength.A
                           : m.strength.yield_stress;
  std::string text = format("  material %-14s rho0 %g kg/m^3, G %.4g GPa, c_L %.0f m/s, c_S %.0f m/s, eos %s",
                            m.name.c_str(), m.density, m.shear_modulus / 1e9, c_long, c_shear, eos_name(m.eos.kind));
  text += std::string(", strength ") + strength_name(m.strength.kind);
  if (yield > 0.0) text += format(" (yield %.4g MPa)", yield / 1e6);
  text += std::string(", damage ") + damage_name(m.damage.kind);
  if (m.damage.regularisation_length > 0.0)
    text += format(" (failure strain regularised to h_ref %g m, eps_loc %g)", m.damage.regularisation_length,
                   m.damage.localisation_strain);
  if (m.explosive.present) text += format(", explosive D %.0f m/s, p_CJ %.4g GPa", m.explosive.detonation_velocity, m.explosive.cj_pressure / 1e9);
  return text;
}

// The limits of the first pass and what they mean for the run's length. The steps a run takes are
// those of its state: an impact shrinks them as it compresses and distorts elements and particles.
void describe_time_step(const deck::Model& model, const Simulation& sim, bool elements, bool particles) {
  const StepLimits& limit = sim.step_limits();
  std::string limits;
  const auto add = [&](const char* what, double dt) {
    if (dt < HUGE_VAL) limits += (limits.empty() ? "" : ", ") + format("%s %.3e s", what, dt);
  };
  if (particles) add(format("particles (cfl %.2f)", model.effective_cfl()).c_str(), limit.particles);
  if (elements) add(format("elements (cfl %.2f)", model.fem_cfl()).c_str(), limit.elements);
  add("contact springs", limit.coupling);
  const double controlling = std::min({limit.particles, limit.elements, limit.coupling});
  const char* controller = controlling == limit.coupling    ? "contact springs"
                           : controlling == limit.particles ? "particles"
                                                            : "elements";
  log_info("time step limits at t = 0: " + limits + "; the " + controller + " control");
  log_info(format("first step %.3e s; at the t = 0 limit %.3e s, about %.0f steps to end_time %.3e s "
                  "(the step follows the state: SPH runs in decks/ took 1.0-1.2 times this, 4.5 where the "
                  "material fails, FE impacts 1.5-3.7, a blast 0.26; docs/deck.md)",
                  sim.clock().dt, controlling, std::ceil(model.run.end_time / controlling), model.run.end_time));
}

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

  log_info("deck: " + model.deck_path + (model.title.empty() ? "" : "  (" + model.title + ")"));
  log_info(format("materials: %zu, bodies: %zu, walls: %zu, boundary conditions: %zu, initial conditions: %zu",
                  model.materials.size(), bodies, model.walls.size(), model.boundaries.size(), model.initials.size()));
  for (const deck::Material& m : model.materials) log_info(describe_material(m));
  double total[6] = {0, 0, 0, 0, 0, 0}, elements = 0;
  for (std::size_t b = 0; b < bodies; ++b) {
    const deck::Body& body_deck = model.bodies[b];
    const double* g = &global[6 * b];
    const double expected = model.materials[body_deck.material].density * geometry::shape_volume(body_deck.shape);
    const bool fe = body_deck.method == deck::Method::Fem;
    const deck::FemSettings fem = model.fem_of(body_deck);
    const std::string formulation =
        fe ? std::string(element_name(fem.element)) + ", hourglass " +
                 (fem.hourglass == deck::HourglassKind::Viscous ? "viscous " : "stiffness ") + number(fem.hourglass_coefficient)
           : std::string(distribution_name(body_deck.distribution));
    log_info(format("  body %-12s %s (%s), spacing %g m, material %s: %.0f %s, mass %.6e kg (shape %+.2f%%), "
                    "momentum [%.4e %.4e %.4e] kg m/s",
                    body_deck.name.c_str(), method_name(body_deck.method), formulation.c_str(), body_deck.spacing,
                    model.materials[body_deck.material].name.c_str(), g[0], fe ? "elements" : "particles", g[1],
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
  describe_time_step(model, sim, elements > 0.0, total[0] > 0.0);
  if (total[0] > 0.0)
    log_info(std::string("SPH energy update: ") +
             (model.sph.energy == deck::EnergyUpdate::Compatible
                  ? "compatible (the work of the pair forces; exact books without walls and ties)"
                  : "material (each particle's stress power; first order in dt in shocks)"));
  for (const deck::HybridPlate& hybrid : model.hybrids)
    log_info(format("  hybrid plate %s: SPH core %s (radius %g m through the plate) tied to FE ring %s (plate_with_hole)",
                    hybrid.name.c_str(), model.bodies[hybrid.core].name.c_str(),
                    model.bodies[hybrid.core].shape.radius, model.bodies[hybrid.ring].name.c_str()));
  for (const deck::ContactPair& pair : model.contacts) log_info("  " + describe_contact(model, pair));
  if (const TieCoupling* ties = sim.ties(); ties && !sim.tied_counts().empty())
    for (std::size_t k = 0; k < ties->pairs().size(); ++k)
      log_info("  ties " + model.bodies[ties->pairs()[k].first].name + " -> " +
               model.bodies[ties->pairs()[k].second].name + ": " + std::to_string(sim.tied_counts()[k]) +
               " particles tied to its faces with their offsets");
  log_info("output folder: " + model.output.dir);
}

}  // namespace hvi::driver
