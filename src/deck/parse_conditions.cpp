// Rigid walls, boundary constraints, initial conditions and detonations: entries that act on the
// bodies declared before them.
#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

std::optional<Shape> optional_region(const TableReader& entry) {
  if (auto region = entry.optional_table("region")) return parse_shape(*region, ShapeUse::Region);
  return std::nullopt;
}

}  // namespace

std::vector<Wall> parse_walls(const TableReader& deck) {
  std::vector<Wall> walls;
  for (const TableReader& entry : deck.array_of_tables("wall")) {
    entry.reject_unknown_keys({"point", "normal", "friction", "penalty", "allow_initial_penetration"});
    Wall wall;
    wall.point = entry.vec3("point");
    wall.normal = entry.direction("normal");
    wall.friction = entry.optional_number("friction", Range::at_least(0)).value_or(wall.friction);
    wall.penalty = entry.optional_number("penalty", Range::above(0)).value_or(wall.penalty);
    wall.allow_initial_penetration = entry.optional_bool("allow_initial_penetration").value_or(false);
    wall.where = entry.location();
    walls.push_back(wall);
  }
  return walls;
}

std::vector<Boundary> parse_boundaries(const TableReader& deck, const BodyNames& names) {
  std::vector<Boundary> boundaries;
  for (const TableReader& entry : deck.array_of_tables("boundary")) {
    entry.reject_unknown_keys({"body", "region", "fix", "velocity"});
    Boundary boundary;
    boundary.region = optional_region(entry);
    for (const std::string& axis : entry.name_list("fix", {"x", "y", "z"}))
      boundary.fix[axis[0] - 'x'] = true;
    boundary.velocity = entry.optional_vec3("velocity").value_or(boundary.velocity);
    boundary.where = entry.location();
    for (const int body : names.of(entry, "body")) {
      boundary.body = body;
      boundaries.push_back(boundary);
    }
  }
  return boundaries;
}

std::vector<Initial> parse_initials(const TableReader& deck, const BodyNames& names) {
  std::vector<Initial> initials;
  for (const TableReader& entry : deck.array_of_tables("initial")) {
    entry.reject_unknown_keys({"body", "region", "internal_energy", "velocity", "angular_velocity", "center"});
    Initial initial;
    initial.region = optional_region(entry);
    initial.internal_energy = entry.optional_number("internal_energy", Range::at_least(0));
    initial.velocity = entry.optional_vec3("velocity");
    initial.angular_velocity = entry.optional_vec3("angular_velocity");
    if (entry.has("center") && !initial.angular_velocity)
      entry.fail("center", "is the centre of a spin: give angular_velocity too");
    initial.center = entry.optional_vec3("center").value_or(initial.center);
    if (!initial.internal_energy && !initial.velocity && !initial.angular_velocity)
      entry.fail_here("internal_energy",
                      entry.what() + " sets nothing: give internal_energy, velocity and/or angular_velocity");
    initial.where = entry.location();
    for (const int body : names.of(entry, "body")) {
      initial.body = body;
      initials.push_back(initial);
    }
  }
  return initials;
}

std::vector<Detonation> parse_detonations(const TableReader& deck, const std::vector<Body>& bodies,
                                          const std::vector<Material>& materials) {
  std::vector<std::string> body_names;
  for (const Body& body : bodies) body_names.push_back(body.name);
  std::vector<Detonation> detonations;
  for (const TableReader& entry : deck.array_of_tables("detonation")) {
    entry.reject_unknown_keys({"body", "point", "time"});
    Detonation detonation;
    detonation.body = index_of_name(entry, "body", body_names, "[[body]]");
    const Material& material = materials[bodies[detonation.body].material];
    if (!material.explosive.present)
      entry.fail("body", "body '" + bodies[detonation.body].name + "' is made of '" + material.name +
                             "', which is not an explosive (no [explosive] table)");
    detonation.point = entry.vec3("point");
    detonation.time = entry.optional_number("time", Range::at_least(0)).value_or(0.0);
    detonation.where = entry.location();
    detonations.push_back(detonation);
  }
  return detonations;
}

}  // namespace hvi::deck::detail
