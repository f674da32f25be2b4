#pragma once
// Element erosion (thesis 3.2.5 "element erosion"): an element that fails is removed from the force
// pass for good. Its row stays (state for output, mass on its nodes, so momentum is kept); the force
// pass skips it: no forces, no time-step limit. Why an element eroded is kept as bits of `eroded`.
#include <cmath>
#include <cstdint>
#include <span>

#include "hvi/fem/element_set.hpp"

namespace hvi::fem {

enum ErosionBits : std::uint8_t {
  kErodedInverted = 1,       // non-positive volume or Jacobian (or a non-finite state): cannot go on
  kErodedFailed = 2,         // the material failed (damage, spall): at every point of the element
  kErodedPlasticStrain = 4,  // mean equivalent plastic strain above the limit
  kErodedTimeStep = 8,       // element time step below the limit (a squashed element would stall the run)
};

// When the force pass erodes an element. The defaults erode only what cannot be computed or has failed.
struct ErosionLimits {
  bool erode_failed = true;              // erode when the material has failed (else keep it, shear- and tension-free)
  double max_plastic_strain = HUGE_VAL;  // on the mean equivalent plastic strain of the element's points
  double min_time_step = 0.0;            // on the element's critical dt (3.2.17), before any CFL factor
};

// node_active[n] = 1 for nodes of at least one active element in rows [0, n_owned), 0 otherwise
// (free nodes left by erosion: the driver may turn them into free masses or drop them).
void mark_nodes_of_active_elements(const ElementSet& elements, std::span<std::uint8_t> node_active);

}  // namespace hvi::fem
