// Johnson-Cook damage (thesis 4.1.15): f = 1 / eps_f with the failure strain
//   eps_f = (D1 + D2 exp(D3 eta)) (1 + D4 ln rate*) (1 + D5 T*),
// rate* = rate / strain_rate_ref (at least 1: below the reference rate the quasi-static failure strain)
// and T* = (T - T_room) / (T_melt - T_room) in [0, 1], as in the JC strength law (4.1.3); without a
// melting temperature above T_room, T* = 0.
#include <algorithm>
#include <cmath>

#include "damage_models.hpp"

namespace hvi::material::detail {

namespace {

// exp() of larger arguments overflows; such a D2 exp(D3 eta) means no failure anyway.
constexpr double kMaxExponent = 700.0;

// The references of rate* and T*: the [damage] keys when given, else the strength law's constants —
// the reference rate of johnson_cook (StrengthParams' default 1/s for the other laws), the
// temperatures of johnson_cook, cowper_symonds and rusinek_klepaczko (the material's [thermal]
// room_temperature and no T* for a law without any).
double reference_rate(const MaterialModel& model) {
  return model.damage.strain_rate_ref.value_or(model.strength.strain_rate_ref);
}

bool has_temperatures(deck::StrengthKind kind) {
  return kind == deck::StrengthKind::JohnsonCook || kind == deck::StrengthKind::CowperSymonds ||
         kind == deck::StrengthKind::RusinekKlepaczko;
}
double melting_temperature(const MaterialModel& model) {
  if (model.damage.T_melt) return *model.damage.T_melt;
  return has_temperatures(model.strength.kind) ? model.strength.T_melt : 0.0;
}
double room_temperature(const MaterialModel& model) {
  if (model.damage.T_room) return *model.damage.T_room;
  return has_temperatures(model.strength.kind) ? model.strength.T_room : model.thermal.room_temperature;
}

}  // namespace

double johnson_cook_damage_rate(const MaterialModel& model, const DamageInput& in, const StressState& stress) {
  const deck::DamageParams& p = model.damage;
  double eps_f = p.D1 + p.D2 * std::exp(std::min(p.D3 * stress.triaxiality, kMaxExponent));
  if (p.D4 != 0.0) eps_f *= 1.0 + p.D4 * std::log(std::max(in.plastic_strain_rate / reference_rate(model), 1.0));
  if (p.D5 != 0.0) {
    const double T_room = room_temperature(model), T_melt = melting_temperature(model);
    const double T_star = T_melt > T_room ? std::clamp((in.temperature - T_room) / (T_melt - T_room), 0.0, 1.0) : 0.0;
    eps_f *= 1.0 + p.D5 * T_star;
  }
  // A fit with D1 < 0 gives eps_f <= 0 above some triaxiality (6061-T6: eta > 1.35), where any
  // plastic increment would fail the point: the tension behind a reflected shock then fails whole
  // layers at small strain. The bound keeps such points to a failure strain (docs/deck.md).
  eps_f = std::max(eps_f, p.minimum_failure_strain);
  // The bound belongs to the constants, so it applies at their size: the regularisation comes after.
  eps_f = regularised_failure_strain(p, eps_f, in.size);
  return eps_f > 0.0 ? 1.0 / eps_f : HUGE_VAL;
}

}  // namespace hvi::material::detail
