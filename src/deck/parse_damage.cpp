// [damage] of a material (docs/deck.md): one damage model of thesis 4.1.2 with its own keys, and the keys
// every model takes: the modifications of 6.3.4 (triaxiality cutoff, threshold strain, coupling 2.3.27,
// initial damage 6.3.1) and a spall pressure.
#include <algorithm>

#include "sections.hpp"

namespace hvi::deck::detail {

namespace {

struct DamageKindKeys {
  std::string_view name;
  DamageKind kind;
  std::vector<std::string_view> keys;  // the model's own keys
};

const std::vector<DamageKindKeys> kDamageKinds = {
    {"johnson_cook",
     DamageKind::JohnsonCook,
     {"D1", "D2", "D3", "D4", "D5", "strain_rate_ref", "T_melt", "T_room", "minimum_failure_strain",
      "regularisation_length", "localisation_strain"}},
    {"lemaitre", DamageKind::Lemaitre, {"critical_damage", "S", "t"}},
    {"rittel", DamageKind::Rittel, {"critical_strain", "fracture_energy", "b"}},
    {"cockcroft_latham", DamageKind::CockcroftLatham, {"critical_work"}},
    {"hosford_coulomb",
     DamageKind::HosfordCoulomb,
     {"a", "b", "c", "n", "regularisation_length", "localisation_strain"}}};

const std::vector<std::string_view> kCommonKeys = {"kind",     "triaxiality_cutoff", "threshold_strain",
                                                   "coupling", "initial_max",        "initial_length",
                                                   "initial_seed", "spall_pressure"};

bool contains(const std::vector<std::string_view>& words, std::string_view word) {
  return std::find(words.begin(), words.end(), word) != words.end();
}

// Every key of [damage], whatever the kind (for the did-you-mean of a table without a kind).
std::vector<std::string_view> all_keys() {
  std::vector<std::string_view> keys = kCommonKeys;
  for (const DamageKindKeys& kind : kDamageKinds)
    for (std::string_view key : kind.keys)
      if (!contains(keys, key)) keys.push_back(key);
  return keys;
}

// A key of another model is named as such; any other unknown key gets a did-you-mean among this
// model's keys.
void check_keys(const TableReader& damage, const DamageKindKeys& kind) {
  std::vector<std::string_view> known = kCommonKeys;
  known.insert(known.end(), kind.keys.begin(), kind.keys.end());
  for (std::string_view key : all_keys()) {
    if (contains(known, key) || !damage.has(key)) continue;
    std::string message = "'";
    message.append(key).append("' is a key of damage kind ");
    bool first = true;
    for (const DamageKindKeys& other : kDamageKinds) {
      if (!contains(other.keys, key)) continue;
      message.append(first ? "'" : " or '").append(other.name).append("'");
      first = false;
    }
    message.append(", not of '").append(kind.name).append("'");
    damage.fail(key, message);
  }
  damage.reject_unknown_keys(known);
}

// rate* and T* (4.1.15) need references: the [damage] keys, else the strength law's (the same rule as
// damage_johnson_cook.cpp): a reference rate from johnson_cook, temperatures from johnson_cook,
// cowper_symonds or rusinek_klepaczko.
void check_references(const TableReader& damage, const DamageParams& params, const StrengthParams& strength) {
  const bool law_rate = strength.kind == StrengthKind::JohnsonCook;
  const bool law_temperatures = law_rate || strength.kind == StrengthKind::CowperSymonds ||
                                strength.kind == StrengthKind::RusinekKlepaczko;
  if (params.D4 != 0.0 && !params.strain_rate_ref && !law_rate)
    damage.fail_here("strain_rate_ref",
                     "damage kind 'johnson_cook' with D4 != 0 needs strain_rate_ref (rate* = rate / "
                     "strain_rate_ref): give it in " + damage.what() + " or use a johnson_cook strength law");
  if (params.D5 != 0.0 && !params.T_melt && !law_temperatures)
    damage.fail_here("T_melt",
                     "damage kind 'johnson_cook' with D5 != 0 needs T_melt (T* = (T - T_room) / (T_melt - "
                     "T_room)): give it in " + damage.what() +
                         " or use a johnson_cook, cowper_symonds or rusinek_klepaczko strength law");
  if (params.T_melt && !params.T_room && law_temperatures && *params.T_melt <= strength.T_room)
    damage.fail("T_melt", "must be above the strength law's T_room (" + format_number(strength.T_room) +
                              "), got " + format_number(*params.T_melt));
  if (params.T_room && !params.T_melt && law_temperatures && *params.T_room >= strength.T_melt)
    damage.fail("T_room", "must be below the strength law's T_melt (" + format_number(strength.T_melt) +
                              "), got " + format_number(*params.T_room));
}

// The crack-band scaling of a strain-based failure strain (johnson_cook, hosford_coulomb).
void parse_regularisation(const TableReader& damage, DamageParams& params) {
  params.regularisation_length = damage.optional_number("regularisation_length", Range::above(0)).value_or(0.0);
  params.localisation_strain = damage.optional_number("localisation_strain", Range::at_least(0)).value_or(0.0);
  if (damage.has("localisation_strain") && !(params.regularisation_length > 0.0))
    damage.fail("localisation_strain", "needs regularisation_length (the size the failure strain holds at)");
}

void parse_johnson_cook(const TableReader& damage, const StrengthParams& strength, DamageParams& params) {
  params.D1 = damage.number("D1");
  params.D2 = damage.number("D2");
  params.D3 = damage.number("D3");
  params.D4 = damage.optional_number("D4").value_or(0.0);
  params.D5 = damage.optional_number("D5").value_or(0.0);
  params.strain_rate_ref = damage.optional_number("strain_rate_ref", Range::above(0));
  params.T_melt = damage.optional_number("T_melt", Range::above(0));
  params.T_room = damage.optional_number("T_room", Range::above(0));
  params.minimum_failure_strain = damage.optional_number("minimum_failure_strain", Range::above(0)).value_or(0.0);
  if (params.T_melt && params.T_room && *params.T_melt <= *params.T_room)
    damage.fail("T_melt", "must be above T_room (" + format_number(*params.T_room) + "), got " +
                              format_number(*params.T_melt));
  check_references(damage, params, strength);
  parse_regularisation(damage, params);
}

void parse_lemaitre(const TableReader& damage, DamageParams& params) {
  params.critical_damage =
      damage.optional_number("critical_damage", Range::left_open(0, 1)).value_or(params.critical_damage);
  params.S = damage.number("S", Range::above(0));
  params.t = damage.number("t", Range::above(0));
}

void parse_rittel(const TableReader& damage, DamageParams& params) {
  params.critical_strain = damage.number("critical_strain", Range::at_least(0));
  params.fracture_energy = damage.number("fracture_energy", Range::above(0));
  params.b = damage.optional_number("b", Range::above(0)).value_or(params.b);
}

void parse_hosford_coulomb(const TableReader& damage, DamageParams& params) {
  params.hc_a = damage.number("a", Range::at_least(1));  // a >= 1: a convex Hosford surface
  params.hc_b = damage.number("b", Range::above(0));
  params.hc_c = damage.number("c", Range::at_least(0));
  params.hc_n = damage.number("n", Range::above(0));
  parse_regularisation(damage, params);
}

// The modifications of 6.3.4 and the spall pressure, the same for every model.
void parse_modifiers(const TableReader& damage, DamageParams& params) {
  params.triaxiality_cutoff = damage.optional_number("triaxiality_cutoff");
  params.threshold_strain = damage.optional_number("threshold_strain", Range::at_least(0)).value_or(0.0);
  params.coupling = damage.optional_number("coupling", Range::at_least(0)).value_or(0.0);
  params.initial_max = damage.optional_number("initial_max", Range::right_open(0, 1)).value_or(0.0);
  if (params.initial_max >= params.critical_damage)
    damage.fail("initial_max", "must be below critical_damage (" + format_number(params.critical_damage) +
                                   "), got " + format_number(params.initial_max));
  params.initial_length = damage.optional_number("initial_length", Range::at_least(0)).value_or(0.0);
  if (params.initial_length > 0.0 && !(params.initial_max > 0.0))
    damage.fail("initial_length", "needs initial_max > 0 (the initial damage it spreads over grains)");
  params.initial_seed = static_cast<std::uint64_t>(damage.optional_integer("initial_seed", Range::at_least(0)).value_or(0));
  if (params.initial_seed != 0 && !(params.initial_max > 0.0))
    damage.fail("initial_seed", "needs initial_max > 0 (the initial damage it draws)");
  params.spall_pressure = damage.optional_number("spall_pressure");
  if (params.spall_pressure && *params.spall_pressure >= 0.0)
    damage.fail("spall_pressure",
                "must be < 0 (a tension), got " + format_number(*params.spall_pressure));
}

}  // namespace

DamageParams parse_damage(const TableReader& damage, const ElasticConstants* elastic,
                          const StrengthParams& strength) {
  if (!damage.has("kind")) damage.reject_unknown_keys(all_keys());
  std::vector<Option<DamageKind>> options;
  for (const DamageKindKeys& kind : kDamageKinds) options.push_back({kind.name, kind.kind});
  DamageParams params;
  params.kind = damage.choice("kind", options);
  params.where = damage.location();
  const DamageKindKeys& kind =
      *std::find_if(kDamageKinds.begin(), kDamageKinds.end(), [&](const auto& k) { return k.kind == params.kind; });
  // Damage grows with the plastic strain (and Lemaitre's -Y, 4.1.17, needs E and nu): a fluid (no
  // [elastic], strength "none") has none.
  if (!elastic)
    damage.fail("kind", "[damage] needs a material with strength (and its [elastic] table): damage grows "
                        "with the plastic strain");
  check_keys(damage, kind);
  switch (params.kind) {
    case DamageKind::JohnsonCook:
      parse_johnson_cook(damage, strength, params);
      break;
    case DamageKind::Lemaitre:
      parse_lemaitre(damage, params);
      break;
    case DamageKind::Rittel:
      parse_rittel(damage, params);
      break;
    case DamageKind::CockcroftLatham:
      params.critical_work = damage.number("critical_work", Range::above(0));
      break;
    case DamageKind::HosfordCoulomb:
      parse_hosford_coulomb(damage, params);
      break;
    case DamageKind::None:
      break;
  }
  parse_modifiers(damage, params);
  return params;
}

}  // namespace hvi::deck::detail
