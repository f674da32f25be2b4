// [[body]] entries: a material, a discretisation and a shape filled with particles or elements.
#include <algorithm>

#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

const std::vector<Option<Method>> kMethods = {{"sph", Method::Sph}, {"fem", Method::Fem}};
const std::vector<Option<Distribution>> kDistributions = {{"lattice", Distribution::Lattice},
                                                          {"cylindrical", Distribution::Cylindrical}};

// A graded box is a mesh (its particles would come from the shape, ungraded), and its grading
// centre is on a face or at least a spacing inside it, or the element between would be thinner.
void check_box_grading(const TableReader& shape, const Body& body) {
  if (body.method == Method::Sph)
    shape.fail("grading", "grades the hexahedral mesh of a box: it needs method = \"fem\" (SPH particles "
                          "fill the box on a uniform lattice)");
  const BoxGrading& grading = *body.shape.grading;
  const TableReader g = shape.table("grading");
  for (int c = 0; c < 3; ++c) {
    if (grading.ratio[c] == 1.0) continue;
    const double lo = body.shape.min[c], hi = body.shape.max[c], at = grading.center[c];
    const double gap = std::min(at - lo, hi - at);
    if (gap > 0.0 && gap < body.spacing * (1.0 - 1e-9)) {
      const std::string message = std::string("lies ") + format_number(gap) + " from a face of the box in " +
                                  "xyz"[c] + ", less than the spacing " + format_number(body.spacing) +
                                  ": put it on the face or at least one spacing inside";
      if (g.has("center")) throw InputError(g.location_of(*g.array("center").get(c)), g.path("center"), message);
      g.fail_here("center", "the default (the middle of the box) " + message);
    }
  }
}

Body parse_body(const TableReader& entry, const std::vector<std::string>& material_names,
                const std::vector<std::string>& body_names) {
  entry.reject_unknown_keys(
      {"name", "material", "method", "spacing", "shape", "distribution", "velocity", "element", "hourglass"});
  Body body;
  body.name = unique_name(entry, "name", body_names);
  body.material = index_of_name(entry, "material", material_names, "[[material]]");
  body.method = entry.optional_choice("method", kMethods).value_or(body.method);
  body.spacing = entry.number("spacing", Range::above(0));
  body.shape = parse_shape(entry.table("shape"), ShapeUse::Body);
  // Meshes only: the particle generators fill closed analytic shapes.
  if (body.method == Method::Sph &&
      (body.shape.kind == ShapeKind::PlateWithHole || body.shape.kind == ShapeKind::MeshFile))
    entry.fail("shape", std::string("shape kind \"") +
                            (body.shape.kind == ShapeKind::PlateWithHole ? "plate_with_hole" : "mesh_file") +
                            "\" is a hexahedral mesh: it needs method = \"fem\"");
  if (body.method == Method::Fem && body.shape.kind == ShapeKind::ParticleFile)
    entry.fail("shape", "shape kind \"particle_file\" holds SPH particles: it needs method = \"sph\"");
  if (body.shape.grading) check_box_grading(entry.table("shape"), body);
  body.distribution = entry.optional_choice("distribution", kDistributions).value_or(body.distribution);
  if (entry.has("distribution") && body.shape.kind == ShapeKind::ParticleFile)
    entry.fail("distribution", "the particle file places the particles: leave distribution out");
  if (body.distribution == Distribution::Cylindrical && body.shape.kind == ShapeKind::Box)
    entry.fail("distribution", "\"cylindrical\" (thesis 4.4.1) needs a cylinder, sphere or revolved shape; "
                               "use \"lattice\" for a box");
  body.velocity = entry.optional_vec3("velocity").value_or(body.velocity);
  body.element = entry.optional_choice("element", kElementKinds);
  if (body.element && body.method == Method::Sph)
    entry.fail("element", "chooses the hexahedron of an FE body: it needs method = \"fem\"");
  if (auto hourglass = entry.optional_table("hourglass")) {
    if (body.method == Method::Sph)
      entry.fail("hourglass", "sets the hourglass control of an FE body's elements: it needs method = \"fem\"");
    hourglass->reject_unknown_keys({"kind", "coefficient"});
    body.hourglass = hourglass->optional_choice("kind", kHourglassKinds);
    body.hourglass_coefficient = hourglass->optional_number("coefficient", Range::at_least(0));
  }
  body.where = entry.location();

  // A spacing coarser than the shape leaves at most one layer of particles: surely a unit slip.
  const auto [dimension, what] = smallest_dimension(body.shape);
  if (body.spacing > dimension)
    entry.fail("spacing", "spacing " + format_number(body.spacing) + " is larger than " + what + " (" +
                              format_number(dimension) + ")");
  return body;
}

// A hybrid_plate entry: the SPH core (a cylinder of core_radius through the plate's thickness, on
// its normal) and the FE ring (the plate_with_hole mesh around it), thesis 4.4.2.
std::array<Body, 2> expand_hybrid_plate(const TableReader& entry, const std::vector<std::string>& material_names,
                                        const std::vector<std::string>& body_names) {
  entry.reject_unknown_keys(
      {"name", "material", "spacing", "shape", "distribution", "velocity", "element", "hourglass", "method"});
  if (entry.has("method"))
    entry.fail("method", "a hybrid_plate is an SPH core and an FE ring (thesis 4.4.2): leave method out");
  const std::string name = unique_name(entry, "name", body_names);
  Body core, ring;
  core.name = name + "_core";
  ring.name = name + "_ring";
  for (const std::string& part : {core.name, ring.name})
    for (const std::string& other : body_names)
      if (other == part) entry.fail("name", "the hybrid plate's part '" + part + "' is already the name of an earlier body");
  core.material = ring.material = index_of_name(entry, "material", material_names, "[[material]]");
  core.spacing = ring.spacing = entry.number("spacing", Range::above(0));
  ring.shape = parse_hybrid_plate(entry.table("shape"));
  ring.method = Method::Fem;
  core.method = Method::Sph;
  core.shape.kind = ShapeKind::Cylinder;
  core.shape.radius = ring.shape.hole_radius;
  core.shape.length = ring.shape.thickness;
  core.shape.axis = ring.shape.axis;
  for (int c = 0; c < 3; ++c) core.shape.base[c] = ring.shape.center[c] - 0.5 * ring.shape.thickness * ring.shape.axis[c];
  core.shape.where = ring.shape.where;
  core.distribution = entry.optional_choice("distribution", kDistributions).value_or(core.distribution);
  core.velocity = ring.velocity = entry.optional_vec3("velocity").value_or(core.velocity);
  ring.element = entry.optional_choice("element", kElementKinds);
  if (auto hourglass = entry.optional_table("hourglass")) {
    hourglass->reject_unknown_keys({"kind", "coefficient"});
    ring.hourglass = hourglass->optional_choice("kind", kHourglassKinds);
    ring.hourglass_coefficient = hourglass->optional_number("coefficient", Range::at_least(0));
  }
  core.where = ring.where = entry.location();
  for (const Body* body : {&core, &ring}) {
    const auto [dimension, what] = smallest_dimension(body->shape);
    if (body->spacing > dimension)
      entry.fail("spacing", "spacing " + format_number(body->spacing) + " is larger than " + what + " (" +
                                format_number(dimension) + ")");
  }
  return {core, ring};
}

}  // namespace

std::vector<Body> parse_bodies(const TableReader& deck, const std::vector<Material>& materials,
                               std::vector<HybridPlate>& hybrids) {
  std::vector<std::string> material_names;
  for (const Material& material : materials) material_names.push_back(material.name);

  std::vector<Body> bodies;
  std::vector<std::string> body_names;  // bodies and hybrid plates: every name is taken once
  for (const TableReader& entry : deck.array_of_tables("body")) {
    const auto shape = entry.optional_table("shape");
    if (shape && shape->has("kind") && shape->string("kind") == "hybrid_plate") {
      const std::array<Body, 2> parts = expand_hybrid_plate(entry, material_names, body_names);
      HybridPlate hybrid{entry.string("name"), static_cast<int>(bodies.size()), static_cast<int>(bodies.size()) + 1,
                         entry.location()};
      for (const Body& part : parts) {
        bodies.push_back(part);
        body_names.push_back(part.name);
      }
      body_names.push_back(hybrid.name);
      hybrids.push_back(hybrid);
      continue;
    }
    bodies.push_back(parse_body(entry, material_names, body_names));
    body_names.push_back(bodies.back().name);
  }
  return bodies;
}

BodyNames::BodyNames(const std::vector<Body>& bodies, const std::vector<HybridPlate>& hybrids) {
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    names.push_back(bodies[b].name);
    parts.push_back({static_cast<int>(b)});
  }
  for (const HybridPlate& hybrid : hybrids) {
    names.push_back(hybrid.name);
    parts.push_back({hybrid.core, hybrid.ring});
  }
}

const std::vector<int>& BodyNames::of(const TableReader& entry, std::string_view key) const {
  return parts[index_of_name(entry, key, names, "[[body]]")];
}

const std::vector<int>& BodyNames::of_name(const std::string& name) const {
  return parts[std::find(names.begin(), names.end(), name) - names.begin()];
}

}  // namespace hvi::deck::detail
