#pragma once
// The two SPH particle distributions (thesis 4.4.1), called by generate_particles once the body
// has been checked. Both return particles in a fixed order that depends on the body alone.
#include "hvi/deck/model.hpp"
#include "hvi/geometry/particles_from_shape.hpp"

namespace hvi::geometry {

// Cubic lattice cut by the shape (thesis Fig. 4.5); may return no particle for a too coarse spacing.
ParticleCloud lattice_particles(const deck::Body& body);

// Slices of concentric rings (thesis Fig. 4.7); cylinder, tube, sphere and revolved shapes only.
ParticleCloud cylindrical_particles(const deck::Body& body);

// The particles a shape of kind particle_file names (particle_file.cpp).
ParticleCloud read_particle_file(const deck::Body& body);

}  // namespace hvi::geometry
