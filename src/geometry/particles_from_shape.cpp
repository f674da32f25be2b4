// Entry point of the SPH preprocessor (thesis 4.4.1): checks that the body can be discretised as
// asked and hands it to one of the two distributions.
#include <cmath>
#include <sstream>

#include "distributions.hpp"
#include "hvi/core/error.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace hvi::geometry {

ParticleCloud generate_particles(const deck::Body& body) {
  if (!(body.spacing > 0.0) || !std::isfinite(body.spacing))
    throw InputError(body.where, "body.spacing", "must be a positive number");
  if (body.shape.kind == deck::ShapeKind::ParticleFile) return read_particle_file(body);
  if (!(shape_volume(body.shape) > 0.0))
    throw InputError(body.where, "body.shape", "encloses no volume, so it cannot hold particles");
  if (body.shape.grading)
    throw InputError(body.where, "shape.grading",
                     "grades the hexahedral mesh of an FE body's box; particles fill the box uniformly");
  const bool cylindrical = body.distribution == deck::Distribution::Cylindrical;
  if (cylindrical && (body.shape.kind == deck::ShapeKind::Box || body.shape.kind == deck::ShapeKind::PerforatedPlate))
    throw InputError(body.where, "body.distribution",
                     "\"cylindrical\" needs a cylinder, sphere or revolved shape; "
                     "use \"lattice\" for a box");
  ParticleCloud cloud = cylindrical ? cylindrical_particles(body) : lattice_particles(body);
  if (cloud.position.empty()) {
    std::ostringstream message;
    message << body.spacing << " is too coarse for body '" << body.name
            << "': no lattice point falls inside its shape (use a smaller spacing or "
               "distribution = \"cylindrical\")";
    throw InputError(body.where, "body.spacing", message.str());
  }
  return cloud;
}

}  // namespace hvi::geometry
