#pragma once
// The per-element kernels behind calc_forces_for_elements (element_forces.hpp): one-point, B-bar and
// assumed-strain hexahedra, each a pure function of one element's nodes and state rows.
#include <cmath>
#include <cstddef>
#include <cstdint>

#include "hvi/deck/model.hpp"
#include "hvi/fem/element_set.hpp"
#include "hvi/fem/hex_geometry.hpp"
#include "hvi/fem/hex_hourglass.hpp"
#include "hvi/material/material_point.hpp"

namespace hvi::fem {

// Raw pointers to the element columns, fetched once per pass. Material-point columns are indexed by
// point k = points * element + g.
struct ElementArrays {
  int points = 1;
  double *mass, *reference_volume, *volume, *sound_speed, *hourglass_stress, *lighting_time, *bulk_viscosity, *time_step;
  double *density, *internal_energy, *pressure, *stress_dev, *plastic_strain, *plastic_strain_rate;
  double *temperature, *damage, *plastic_work, *critical_work, *burn_fraction;
  std::uint8_t* failed;

  static ElementArrays of(ElementSet& elements);
  material::PointState load(std::size_t k) const;
  void store(std::size_t k, const material::PointState& state) const;
};

// One element's step: nodes at x^n and x^{n-1/2}, velocities v^{n-1/2}.
struct ElementStep {
  const HexVectors& x;
  const HexVectors& x_mid;
  const HexVectors& v;
  double dt, time;
  const material::MaterialModel& model;
  const deck::FemSettings& settings;
};

struct ElementOutcome {
  bool inverted = false;
  HexVectors force;             // on the nodes, valid unless inverted
  double time_step = HUGE_VAL;
  double hourglass_work = 0.0;  // J
  bool failed = false;          // every material point failed
  double plastic_strain = 0.0;  // mean over the points
};

// Advances material point k of element e to new_density: first the bulk-viscosity work -q_mid d(1/rho)
// (q_mid the mean of the element's last and new q), then the shared material update, with `length`
// the element's current characteristic length (the burn front's width) and V0^(1/3) its size for the
// regularised failure strain. Returns the new longitudinal sound speed.
double advance_material_point(const ElementArrays& a, std::size_t k, std::size_t e, const ElementStep& step,
                              const double* L, double new_density, double q_mid, double length);

// Adds the Flanagan-Belytschko hourglass forces of step.settings (viscous or stiffness form) on the
// configuration step.x, whose hourglass shape vectors and volume the caller gives, to force;
// `stored` holds the element's 12 generalised forces Q, previous_stiffness the stiffness scale of
// its last step, L the step's velocity gradient (spin).
// Returns the work done on the control over the step (one_point_hex.cpp).
double add_hourglass_control(const ElementStep& step, const HourglassShape& shape, double volume, double density,
                             double sound_speed, double previous_stiffness, const double* L, double* stored,
                             HexVectors& force);

// a_s of the element's last step (stiffness form; 0 otherwise), from the volume and sound speed it
// kept: read before the kernel overwrites them.
double last_stiffness_scale(const deck::FemSettings& fem, const ElementArrays& a, std::size_t e);

// The end of every kernel: the element's time step (3.2.17) into out and its row, and the volume,
// sound speed and bulk viscosity the next step starts from.
void keep_element_state(const ElementArrays& a, std::size_t e, const deck::FemSettings& fem, double volume,
                        double sound_speed, double bulk_viscosity, double length, double trace, ElementOutcome& out);

ElementOutcome calc_one_point_hex(const ElementStep& step, const ElementArrays& a, std::size_t e);
ElementOutcome calc_bbar_hex(const ElementStep& step, const ElementArrays& a, std::size_t e);
ElementOutcome calc_assumed_strain_hex(const ElementStep& step, const ElementArrays& a, std::size_t e);

}  // namespace hvi::fem
