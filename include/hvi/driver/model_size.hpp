#pragma once
// The size of a model before anything is allocated (docs/deck.md "Set-up checks"): particle and
// element counts from the bodies' volumes and spacings, and the memory they will take, so that a
// spacing or a size in the wrong unit (radius = 3 meant in mm: 10^11 particles) ends with exit 2 and
// the figure, not with std::bad_alloc.
#include <mpi.h>

#include <cstdint>
#include <string>

#include "hvi/deck/model.hpp"

namespace hvi::driver {

struct ModelSize {
  double particles = 0.0;          // sum over SPH bodies of volume / spacing^3
  double elements = 0.0;           // over FE bodies whose mesh is uniform (box, cylinder, sphere, revolved)
  bool elements_known = true;      // false: some FE body is graded, biased or read from a file
  double bytes = 0.0;              // the whole model's memory at the measured cost per item
};

// Memory per particle and per element of a running model (all its columns, neighbour lists, halos,
// output buffers), measured as the peak resident size of the Application II decks on 2 ranks
// (scripts/validate.sh: 3.5 GB for 1.57 M particles; 0.24 GB for 53 k particles and 97.5 k elements).
inline constexpr double kBytesPerParticle = 2300.0;
inline constexpr double kBytesPerElement = 1300.0;

ModelSize estimate_model_size(const deck::Model& model);
// "memory: about ... GB (... per rank) for about N particles and M elements".
std::string describe_model_size(const ModelSize& size, int ranks);

// Collective. Throws InputError when the model cannot fit: more memory on a node's ranks than the
// node has available (/proc/meminfo MemAvailable), or more items on a rank than 32-bit list offsets
// hold. The message gives the counts, the memory and the bodies that take the most.
void refuse_models_that_cannot_fit(const deck::Model& model, const ModelSize& size, MPI_Comm comm);

}  // namespace hvi::driver
