#pragma once
// Continuum damage (thesis 2.3.4, 4.1.2) with the modifications of 6.3.4: an accumulated damage D
// (failure at D >= D_c), triaxiality cutoff, threshold strain, damage-plasticity coupling
// C_D = 1 - D^(1/c) (2.3.27), random initial damage D0 = D0max rand^2 (6.3.1) and a spall pressure.
// Pure functions of one point's state. The models live one per file (src/material/damage_<model>.cpp):
//   johnson_cook      D += d eps_p / eps_f(eta, rate*, T*)                  (4.1.15)
//   lemaitre          dD/d eps_p = (-Y/S)^t, integrated over the increment  (4.1.16-17)
//   rittel            D = (W - W_crit) / (W_frac - W_crit), W plastic work  (4.1.18-21)
//   cockcroft_latham  D += max(0, sigma_1) d eps_p / W_c                    (4.1.22)
//   hosford_coulomb   D += d eps_p / eps_f(eta, Lode angle)                 (4.1.23-26)
#include <cstdint>

#include "hvi/material/material_model.hpp"
#include "hvi/material/radial_return.hpp"

namespace hvi::material {

// Per-point history the damage models keep.
struct DamageState {
  double damage = 0.0;         // D
  double plastic_work = 0.0;   // W = int sigma_eq* d eps_p (J/m^3), Rittel (4.1.21)
  double critical_work = -1.0; // Rittel W_crit (4.1.18), fixed when eps_p first reaches alpha; < 0 before
};

// What one step's plastic increment looked like, for the damage functions.
struct DamageInput {
  Voigt6 stress_dev{};          // deviator after the return
  double pressure = 0.0;        // p = -tr(sigma)/3
  double plastic_strain = 0.0;  // after the increment
  double plastic_increment = 0.0;
  double plastic_strain_rate = 0.0;
  double temperature = 0.0;
  double flow_stress = 0.0;     // mean flow stress over the increment (coupled), for the plastic work
  double size = 0.0;            // the point's initial size h (m): element V0^(1/3), particle spacing;
                                // 0: a point without one (hvi material), taken at regularisation_length
};

// The failure strain of a strain-based model (johnson_cook, hosford_coulomb) at the point's size:
// crack-band regularisation eps_loc + (eps_f - eps_loc) h_ref / h for eps_f > eps_loc (docs/deck.md
// [damage]); eps_f itself without regularisation_length or without a size.
double regularised_failure_strain(const deck::DamageParams& params, double failure_strain, double size);

// Damage-plasticity coupling C_D = 1 - D^(1/c) (2.3.27); 1 when coupling is off (c = 0). Rittel's
// model softens by its own factor 1 - D^b as well (4.1.19): C_D = (1 - D^b)(1 - D^(1/c)).
double damage_coupling(const deck::DamageParams& params, double damage);

// D0 = initial_max rand^2 (6.3.1), rand in [0, 1). With initial_length = 0 (the thesis) rand is a hash
// of the point's global id; with initial_length = l > 0 it is the rand of the grain that holds the
// point's initial position x: a Voronoi tessellation of space into grains of mean size l, one seed per
// lattice cell of edge l, at a hashed place inside it. Either way D0 does not change with the number
// of ranks or the order of the points, and with a grain size it does not change with the spacing
// either: the weak spots are a property of the material, not of the particle lattice. initial_seed
// picks another realisation of the same statistics (seed 0 is the field of earlier versions).
double initial_damage(const deck::DamageParams& params, std::uint64_t global_id, const double x[3]);

// Adds this increment's damage to `state` (models of 4.1.2 with the modifiers of 6.3.4): none while the
// triaxiality eta = -p / sigma_eq (2.3.26) is below triaxiality_cutoff, none for the part of the
// increment below threshold_strain; D stays at most D_c. Rittel's plastic work is kept regardless.
void accumulate_damage(const MaterialModel& model, const DamageInput& in, DamageState& state);

// Has the point failed: D >= D_c, or the pressure below the spall pressure?
bool damage_failed(const deck::DamageParams& params, const DamageState& state, double pressure);

}  // namespace hvi::material
