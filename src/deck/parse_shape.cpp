// Shapes (docs/deck.md "Shapes"): a body's `shape`, or the `region` of a [[boundary]] / [[initial]].
#include <algorithm>
#include <filesystem>
#include <limits>

#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

// plate_with_hole and mesh_file are hexahedral meshes (geometry/hex_mesh_*.hpp). A hybrid_plate is
// not a shape of one body: parse_bodies.cpp expands it into an SPH core and an FE ring
// (parse_hybrid_plate below).
const std::vector<Option<ShapeKind>> kBodyShapes = {
    {"box", ShapeKind::Box},           {"cylinder", ShapeKind::Cylinder},
    {"sphere", ShapeKind::Sphere},     {"revolved", ShapeKind::Revolved},
    {"plate_with_hole", ShapeKind::PlateWithHole}, {"mesh_file", ShapeKind::MeshFile},
    {"perforated_plate", ShapeKind::PerforatedPlate}, {"particle_file", ShapeKind::ParticleFile}};
const std::vector<Option<MeshFormat>> kMeshFormats = {{"gmsh", MeshFormat::Gmsh}, {"lsdyna", MeshFormat::LsDyna}};
// A region ([[boundary]], [[initial]]) is one of the simple solids.
const std::vector<Option<ShapeKind>> kRegionShapes = {
    {"box", ShapeKind::Box}, {"cylinder", ShapeKind::Cylinder}, {"sphere", ShapeKind::Sphere}};

// grading = { center, ratio }: the bias of the box's mesh (model.hpp BoxGrading); center defaults to
// the middle of the box.
BoxGrading parse_box_grading(const TableReader& g, const Shape& box) {
  g.reject_unknown_keys({"center", "ratio"});
  BoxGrading grading;
  grading.ratio = g.vec3("ratio");
  const toml::array& ratio = g.array("ratio");
  const Range allowed = Range::closed(1, kMaxBoxGradingRatio);
  for (int c = 0; c < 3; ++c) {
    if (!allowed.contains(grading.ratio[c]))
      throw InputError(g.location_of(*ratio.get(c)), g.path("ratio"),
                       std::string("the ") + "xyz"[c] + " ratio " + allowed.describe() + ", got " +
                           format_number(grading.ratio[c]));
  }
  for (int c = 0; c < 3; ++c) grading.center[c] = 0.5 * (box.min[c] + box.max[c]);
  if (g.has("center")) {
    grading.center = g.vec3("center");
    const toml::array& center = g.array("center");
    for (int c = 0; c < 3; ++c)
      if (!(grading.center[c] >= box.min[c] && grading.center[c] <= box.max[c]))
        throw InputError(g.location_of(*center.get(c)), g.path("center"),
                         std::string("must lie inside the box: ") + "xyz"[c] + " = " +
                             format_number(grading.center[c]) + " is outside [" + format_number(box.min[c]) +
                             ", " + format_number(box.max[c]) + "]");
  }
  return grading;
}

void parse_box(const TableReader& r, Shape& shape, ShapeUse use) {
  r.reject_unknown_keys({"kind", "min", "max", "grading"});
  shape.min = r.vec3("min");
  shape.max = r.vec3("max");
  for (int i = 0; i < 3; ++i)
    if (!(shape.max[i] > shape.min[i]))
      r.fail("max", std::string("must be greater than min in every component; ") + "xyz"[i] + ": max " +
                        format_number(shape.max[i]) + " <= min " + format_number(shape.min[i]));
  if (const auto grading = r.optional_table("grading")) {
    if (use == ShapeUse::Region)
      r.fail("grading", "grades the mesh of an FE body's box; a region has no mesh");
    shape.grading = parse_box_grading(*grading, shape);
  }
}

void parse_cylinder(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "radius", "length", "base", "axis", "inner_radius"});
  shape.radius = r.number("radius", Range::above(0));
  shape.length = r.number("length", Range::above(0));
  shape.base = r.optional_vec3("base").value_or(shape.base);
  shape.axis = r.optional_direction("axis").value_or(shape.axis);
  shape.inner_radius = r.optional_number("inner_radius", Range::right_open(0, shape.radius)).value_or(0.0);
}

void parse_sphere(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "radius", "center"});
  shape.radius = r.number("radius", Range::above(0));
  shape.center = r.optional_vec3("center").value_or(shape.center);
}

// profile = [[z, r], ...]: radius against axial position, z strictly increasing.
void parse_revolved(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "profile", "base", "axis"});
  const std::string key = r.path("profile");
  const toml::array& points = r.array("profile");
  if (points.size() < 2)
    r.fail("profile", "needs at least 2 [z, r] points, got " + std::to_string(points.size()));
  for (const toml::node& point : points) {
    const auto* pair = point.as_array();
    if (!pair || pair->size() != 2)
      throw InputError(r.location_of(point), key, "expected a [z, r] pair of numbers");
    const double z = number_value(*pair->get(0), r.file(), key);
    const double radius = number_value(*pair->get(1), r.file(), key);
    if (!shape.profile.empty() && !(z > shape.profile.back()[0]))
      throw InputError(r.location_of(point), key,
                       "z must increase strictly along the profile; " + format_number(z) + " follows " +
                           format_number(shape.profile.back()[0]));
    if (radius < 0)
      throw InputError(r.location_of(point), key, "r must be >= 0, got " + format_number(radius));
    shape.profile.push_back({z, radius});
  }
  if (std::all_of(shape.profile.begin(), shape.profile.end(), [](const auto& p) { return p[1] == 0.0; }))
    r.fail("profile", "needs a radius > 0 somewhere");
  shape.base = r.optional_vec3("base").value_or(shape.base);
  shape.axis = r.optional_direction("axis").value_or(shape.axis);
}

// The keys a plate with holes shares: its centre and normal, and how its bias mesh is graded.
void parse_plate_placement_and_mesh(const TableReader& r, Shape& shape) {
  shape.center = r.optional_vec3("center").value_or(shape.center);
  shape.axis = r.optional_direction("normal").value_or(shape.axis);
  if (r.has("bias") && r.has("radial_elements"))
    r.fail("radial_elements", "give either bias or radial_elements, not both");
  shape.bias = r.optional_number("bias", Range::at_least(1)).value_or(shape.bias);
  if (const auto count = r.optional_integer("radial_elements", Range::closed(1, 1e6)))
    shape.radial_elements = static_cast<int>(*count);
  if (const auto count = r.optional_integer("layers", Range::closed(1, 1e6))) shape.layers = static_cast<int>(*count);
}

// A rectangular plate with a central hole (thesis 4.4.2), meshed with a bias towards the edges; the
// hole's radius is read from `hole_key` (a hybrid plate's core_radius).
void parse_plate_with_hole(const TableReader& r, Shape& shape, std::string_view hole_key = "hole_radius") {
  r.reject_unknown_keys({"kind", "size", "thickness", hole_key, "center", "normal", "bias", "radial_elements",
                         "layers"});
  const auto size = r.optional_numbers<2>("size");
  if (!size) r.fail_missing("size");
  if (!((*size)[0] > 0) || !((*size)[1] > 0))
    r.fail("size", "both in-plane sizes must be > 0, got [" + format_number((*size)[0]) + ", " +
                       format_number((*size)[1]) + "]");
  shape.size = *size;
  shape.thickness = r.number("thickness", Range::above(0));
  const double half_side = 0.5 * std::min(shape.size[0], shape.size[1]);
  shape.hole_radius = r.number(hole_key, Range::above(0));
  if (!(shape.hole_radius < half_side))
    r.fail(hole_key, "must be smaller than half the plate's smaller side (" + format_number(half_side) +
                              "), got " + format_number(shape.hole_radius));
  parse_plate_placement_and_mesh(r, shape);
}

// A plate with holes on a square pattern (thesis chapter 9): holes = [nx, ny] of hole_radius every
// `pitch`; each pitch x pitch cell is a plate_with_hole tile (bias, radial_elements, layers as there).
void parse_perforated_plate(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "holes", "pitch", "thickness", "hole_radius", "center", "normal", "bias",
                         "radial_elements", "layers"});
  const auto holes = r.optional_numbers<2>("holes");
  if (!holes) r.fail_missing("holes");
  for (int c = 0; c < 2; ++c) {
    if (!((*holes)[c] >= 1) || (*holes)[c] != std::floor((*holes)[c]) || (*holes)[c] > 1e4)
      r.fail("holes", "needs two whole numbers of holes >= 1, got [" + format_number((*holes)[0]) + ", " +
                          format_number((*holes)[1]) + "]");
    shape.holes[c] = static_cast<int>((*holes)[c]);
  }
  shape.pitch = r.number("pitch", Range::above(0));
  shape.size = {shape.holes[0] * shape.pitch, shape.holes[1] * shape.pitch};
  shape.thickness = r.number("thickness", Range::above(0));
  shape.hole_radius = r.number("hole_radius", Range::above(0));
  if (!(shape.hole_radius < 0.5 * shape.pitch))
    r.fail("hole_radius", "must be smaller than half the pitch (" + format_number(0.5 * shape.pitch) + "), got " +
                              format_number(shape.hole_radius));
  parse_plate_placement_and_mesh(r, shape);
}

// A hexahedral mesh from a file; the format follows the extension unless `format` says it.
void parse_mesh_file(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "file", "format", "scale"});
  const std::filesystem::path file = r.string("file");
  shape.mesh_scale = r.optional_number("scale", Range::above(0)).value_or(1.0);
  shape.mesh_file = file.is_absolute() ? file.string() : (std::filesystem::path(r.file()).parent_path() / file).string();
  if (const auto format = r.optional_choice("format", kMeshFormats)) {
    shape.mesh_format = *format;
    return;
  }
  const std::string extension = file.extension().string();
  if (extension == ".msh") shape.mesh_format = MeshFormat::Gmsh;
  else if (extension == ".k" || extension == ".key" || extension == ".dyn") shape.mesh_format = MeshFormat::LsDyna;
  else
    r.fail("file", "cannot tell the mesh format from the extension '" + extension +
                       "': give format = \"gmsh\" or \"lsdyna\"");
}

// An SPH body's particles from a CSV file (hvi convert's *ELEMENT_SPH): read when the particles are
// made (geometry/particle_file.cpp).
void parse_particle_file(const TableReader& r, Shape& shape) {
  r.reject_unknown_keys({"kind", "file", "scale"});
  const std::filesystem::path file = r.string("file");
  shape.mesh_scale = r.optional_number("scale", Range::above(0)).value_or(1.0);
  shape.particle_file =
      file.is_absolute() ? file.string() : (std::filesystem::path(r.file()).parent_path() / file).string();
}

}  // namespace

Shape parse_hybrid_plate(const TableReader& r) {
  Shape ring;
  ring.kind = ShapeKind::PlateWithHole;
  ring.where = r.location();
  parse_plate_with_hole(r, ring, "core_radius");
  return ring;
}

Shape parse_shape(const TableReader& r, ShapeUse use) {
  // A misspelt 'kind' is checked against every shape key so that it gets its hint.
  if (!r.has("kind"))
    r.reject_unknown_keys(
        {"kind", "min", "max", "radius", "length", "base", "axis", "inner_radius", "center", "profile", "size",
         "thickness", "hole_radius", "normal", "bias", "radial_elements", "layers", "file", "format", "grading",
         "core_radius", "holes", "pitch"});
  Shape shape;
  shape.kind = r.choice("kind", use == ShapeUse::Body ? kBodyShapes : kRegionShapes);
  shape.where = r.location();
  switch (shape.kind) {
    case ShapeKind::Box:
      parse_box(r, shape, use);
      break;
    case ShapeKind::Cylinder:
      parse_cylinder(r, shape);
      break;
    case ShapeKind::Sphere:
      parse_sphere(r, shape);
      break;
    case ShapeKind::Revolved:
      parse_revolved(r, shape);
      break;
    case ShapeKind::PlateWithHole:
      parse_plate_with_hole(r, shape);
      break;
    case ShapeKind::PerforatedPlate:
      parse_perforated_plate(r, shape);
      break;
    case ShapeKind::MeshFile:
      parse_mesh_file(r, shape);
      break;
    case ShapeKind::ParticleFile:
      parse_particle_file(r, shape);
      break;
  }
  return shape;
}

std::pair<double, std::string> smallest_dimension(const Shape& shape) {
  switch (shape.kind) {
    case ShapeKind::Box: {
      const double edge =
          std::min({shape.max[0] - shape.min[0], shape.max[1] - shape.min[1], shape.max[2] - shape.min[2]});
      return {edge, "the box's shortest edge"};
    }
    case ShapeKind::Cylinder: {
      std::pair<double, std::string> smallest{2.0 * shape.radius, "the cylinder's diameter"};
      if (shape.length < smallest.first) smallest = {shape.length, "the cylinder's length"};
      const double wall = shape.radius - shape.inner_radius;
      if (shape.inner_radius > 0 && wall < smallest.first)
        smallest = {wall, "the tube's wall thickness (radius - inner_radius)"};
      return smallest;
    }
    case ShapeKind::Sphere:
      return {2.0 * shape.radius, "the sphere's diameter"};
    case ShapeKind::Revolved: {
      double widest = 0.0;
      for (const auto& point : shape.profile) widest = std::max(widest, point[1]);
      const double length = shape.profile.back()[0] - shape.profile.front()[0];
      if (length < 2.0 * widest) return {length, "the profile's length"};
      return {2.0 * widest, "the profile's largest diameter"};
    }
    case ShapeKind::PlateWithHole: {
      const double ligament = 0.5 * std::min(shape.size[0], shape.size[1]) - shape.hole_radius;
      if (ligament < shape.thickness) return {ligament, "the plate's ligament between hole and edge"};
      return {shape.thickness, "the plate's thickness"};
    }
    case ShapeKind::PerforatedPlate: {
      const double ligament = 0.5 * shape.pitch - shape.hole_radius;
      if (ligament < shape.thickness) return {ligament, "the plate's ligament between its holes (pitch / 2 - hole_radius)"};
      return {shape.thickness, "the plate's thickness"};
    }
    case ShapeKind::MeshFile:
      // The file sets the element sizes: any spacing goes.
      return {std::numeric_limits<double>::infinity(), "the mesh file"};
    case ShapeKind::ParticleFile:
      return {std::numeric_limits<double>::infinity(), "the particle file"};
  }
  return {0.0, ""};
}

}  // namespace hvi::deck::detail
