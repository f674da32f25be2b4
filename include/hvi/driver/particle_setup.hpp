#pragma once
// Creation of the particles of a deck at t = 0 (docs/deck.md [[body]], [[initial]], [[boundary]]).
#include <mpi.h>

#include <vector>

#include "hvi/deck/model.hpp"
#include "hvi/material/material_model.hpp"
#include "hvi/sph/particle_set.hpp"

namespace hvi::driver {

// Generates every SPH body, numbers particles by (body, generation order) as global ids, and keeps
// on this rank the contiguous block of ids [N r / P, N (r+1) / P). Sets mass, density, smoothing
// length, velocity, internal energy and pressure, constraint masks and values. Collective
// ([[initial]] energies are shared by the mass inside the region over all ranks).
void create_particles(const deck::Model& model, const std::vector<material::MaterialModel>& materials,
                      sph::ParticleSet& particles, MPI_Comm comm);

}  // namespace hvi::driver
