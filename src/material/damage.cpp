// Damage accumulation with the modifications of thesis 6.3.4, the coupling 2.3.27 and the failure test;
// the models themselves are in damage_<model>.cpp, the initial damage (6.3.1) in initial_damage.cpp.
#include "hvi/material/damage.hpp"

#include <algorithm>
#include <cmath>

#include "damage_models.hpp"

namespace hvi::material {

double damage_coupling(const deck::DamageParams& params, double damage) {
  if (damage <= 0.0) return 1.0;
  const double D = std::min(damage, 1.0);
  double coupling = 1.0;
  if (params.coupling > 0.0) coupling = 1.0 - std::pow(D, 1.0 / params.coupling);   // 2.3.27
  if (params.kind == deck::DamageKind::Rittel) coupling *= 1.0 - std::pow(D, params.b);  // 4.1.19
  return std::max(0.0, coupling);
}

// Crack band (Bazant and Oh's argument, applied to ductile failure): once the strain localises, at
// about eps_loc, the rest of the deformation to fracture concentrates in a band one point wide, and what
// the material fixes is the band's opening to fracture, (eps_f - eps_loc) h_ref at the size h_ref the
// constants were fitted at, not the strain. A point of size h reaches the same opening at
// eps_loc + (eps_f - eps_loc) h_ref / h: the energy a band dissipates to fracture no longer falls with
// the mesh. Below eps_loc the strain is uniform and needs no scaling.
double regularised_failure_strain(const deck::DamageParams& params, double failure_strain, double size) {
  if (!(params.regularisation_length > 0.0) || !(size > 0.0) || !(failure_strain > params.localisation_strain))
    return failure_strain;
  return params.localisation_strain +
         (failure_strain - params.localisation_strain) * params.regularisation_length / size;
}

void accumulate_damage(const MaterialModel& model, const DamageInput& in, DamageState& state) {
  using deck::DamageKind;
  const deck::DamageParams& params = model.damage;
  if (params.kind == DamageKind::None || !(in.plastic_increment > 0.0)) return;
  if (params.kind == DamageKind::Rittel) detail::accumulate_rittel_work(params, in, state);

  const double sigma_eq = von_mises(in.stress_dev);
  const detail::StressState stress{sigma_eq, detail::triaxiality(in.pressure, sigma_eq)};
  // 6.3.4 (iv): no damage below the triaxiality cutoff (eta < -1/3: compression) and none for the
  // part of the increment below the threshold strain.
  if (params.triaxiality_cutoff && stress.triaxiality < *params.triaxiality_cutoff) return;
  const double start = std::max(in.plastic_strain - in.plastic_increment, params.threshold_strain);
  if (in.plastic_strain <= start) return;
  const double increment = in.plastic_strain - start;

  double damage = state.damage;
  switch (params.kind) {
    case DamageKind::JohnsonCook:
      damage += increment * detail::johnson_cook_damage_rate(model, in, stress);
      break;
    case DamageKind::Lemaitre:
      damage = detail::lemaitre_damage(model, in, stress, increment, damage);
      break;
    case DamageKind::Rittel:
      damage = detail::rittel_damage(params, in, start, state);
      break;
    case DamageKind::CockcroftLatham:
      damage += increment * detail::cockcroft_latham_damage_rate(params, in);
      break;
    case DamageKind::HosfordCoulomb:
      damage += increment * detail::hosford_coulomb_damage_rate(params, in, stress);
      break;
    case DamageKind::None:
      break;
  }
  state.damage = std::min(damage, params.critical_damage);
}

bool damage_failed(const deck::DamageParams& params, const DamageState& state, double pressure) {
  if (params.spall_pressure && pressure < *params.spall_pressure) return true;
  return params.kind != deck::DamageKind::None && state.damage >= params.critical_damage;
}

}  // namespace hvi::material
