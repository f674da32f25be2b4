// The mesh of an FE body (hex_mesh_generators.hpp): the generator of its shape, or its mesh file.
#include <cmath>
#include <sstream>

#include "hvi/core/error.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"
#include "hvi/geometry/hex_mesh_import.hpp"

namespace hvi::geometry {

namespace {

HexMesh mesh_of_shape(const deck::Body& body) {
  const deck::Shape& shape = body.shape;
  switch (shape.kind) {
    case deck::ShapeKind::Box: return mesh_box(shape, body.spacing);
    case deck::ShapeKind::Cylinder: return mesh_cylinder(shape, body.spacing);
    case deck::ShapeKind::Sphere: return mesh_sphere(shape, body.spacing);
    case deck::ShapeKind::Revolved: return mesh_revolved(shape, body.spacing);
    case deck::ShapeKind::PlateWithHole: return mesh_plate_with_hole(shape, body.spacing);
    case deck::ShapeKind::PerforatedPlate: return mesh_perforated_plate(shape, body.spacing);
    case deck::ShapeKind::MeshFile: {
      HexMesh mesh = read_mesh_file(shape.mesh_file, shape.mesh_format);
      for (Vec3& x : mesh.node)
        for (double& c : x) c *= shape.mesh_scale;
      return mesh;
    }
    case deck::ShapeKind::ParticleFile:  // parse_bodies.cpp refuses it for an FE body
      throw InputError(body.where, "shape.kind", "\"particle_file\" holds SPH particles, not a mesh");
  }
  return {};
}

}  // namespace

HexMesh generate_hex_mesh(const deck::Body& body) {
  if (!(body.spacing > 0.0) || !std::isfinite(body.spacing))
    throw InputError(body.where, "body.spacing", "must be a positive number");
  HexMesh mesh = mesh_of_shape(body);
  // Generated meshes pass by construction and imported ones are checked element by element while
  // they are read; this guards the solver against anything that slipped through.
  const HexMeshQuality quality = measure_hex_mesh(mesh);
  if (mesh.element.empty() || !(quality.min_jacobian > 0.0)) {
    std::ostringstream message;
    message << "the mesh of body '" << body.name << "' has " << quality.elements
            << " elements and a smallest corner Jacobian of " << quality.min_jacobian
            << "; every corner Jacobian must be positive";
    throw InputError(body.where, "body.shape", message.str());
  }
  return mesh;
}

}  // namespace hvi::geometry
