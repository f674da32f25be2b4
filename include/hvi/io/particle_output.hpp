#pragma once
// Field outputs of particles (docs/output.md "Field output files"): the /particles datasets of one
// output file, written collectively, and the matching XDMF grid description.
#include <span>
#include <string>
#include <vector>

#include "hvi/io/h5file.hpp"
#include "hvi/io/xdmf.hpp"
#include "hvi/sph/particle_set.hpp"

namespace hvi::io {

// Fields beyond the docs/output.md set that a deck may ask for in [output] fields.
bool is_extra_particle_field(const std::string& name);

// Writes /particles/* for the owned rows. `velocity` is the synchronised velocity v^n of the owned
// rows; `extra_fields` may name internal_energy, stress, initial_position and fragment (then
// `fragment` holds the fragment id of each owned row). Collective. Returns the XDMF description of
// the grid (datasets relative to the file).
XdmfGrid write_particles(H5File& file, const sph::ParticleSet& particles, std::span<const double> velocity,
                         const std::vector<std::string>& extra_fields, int rank,
                         std::span<const std::int64_t> fragment = {});

// The XDMF grid of an output file written by write_particles with `points` particles.
XdmfGrid particle_grid(std::int64_t points, const std::vector<std::string>& extra_fields);

}  // namespace hvi::io
