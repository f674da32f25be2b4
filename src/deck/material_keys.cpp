// The keys of one material (docs/deck.md "A material file"): density, [elastic], [eos], [strength],
// [thermal]. The same keys are read from a material file or inline in a [[material]] entry.
#include "sections.hpp"

namespace hvi::deck::detail {

const std::vector<std::string_view> kMaterialKeys = {"name",     "density", "elastic", "eos",
                                                     "strength", "thermal", "damage",  "explosive"};

namespace {

// Either shear_modulus, or youngs_modulus with poisson_ratio; the missing ones follow from isotropy.
ElasticConstants parse_elastic(const TableReader& elastic) {
  elastic.reject_unknown_keys({"shear_modulus", "youngs_modulus", "poisson_ratio"});
  const std::optional<double> shear = elastic.optional_number("shear_modulus", Range::above(0));
  const std::optional<double> youngs = elastic.optional_number("youngs_modulus", Range::above(0));
  const std::optional<double> poisson = elastic.optional_number("poisson_ratio", Range::right_open(0, 0.5));
  if (shear && youngs)
    elastic.fail("youngs_modulus", "give shear_modulus or youngs_modulus + poisson_ratio, not both");
  if (youngs && !poisson) elastic.fail_missing("poisson_ratio");
  if (!shear && !youngs)
    elastic.fail_here(
        "shear_modulus",
        "missing required key 'shear_modulus' (or youngs_modulus + poisson_ratio) in " + elastic.what());

  ElasticConstants out;
  out.poisson_ratio = poisson;
  if (youngs) {
    out.youngs_modulus = youngs;
    out.shear_modulus = *youngs / (2.0 * (1.0 + *poisson));
  } else {
    out.shear_modulus = *shear;
    if (poisson) out.youngs_modulus = 2.0 * *shear * (1.0 + *poisson);
  }
  return out;
}

ThermalParams parse_thermal(const TableReader& thermal) {
  thermal.reject_unknown_keys({"specific_heat", "taylor_quinney", "room_temperature"});
  ThermalParams params;
  params.specific_heat =
      thermal.optional_number("specific_heat", Range::above(0)).value_or(params.specific_heat);
  params.taylor_quinney =
      thermal.optional_number("taylor_quinney", Range::closed(0, 1)).value_or(params.taylor_quinney);
  params.room_temperature =
      thermal.optional_number("room_temperature", Range::above(0)).value_or(params.room_temperature);
  return params;
}

}  // namespace

void validate_material_combination(const TableReader& material, const Material& parsed) {
  const bool jwl = parsed.eos.kind == EosKind::Jwl;
  if (jwl && !parsed.explosive.present)
    material.fail_here("explosive", "an explosive (eos kind \"jwl\") needs an [explosive] table with "
                                    "detonation_velocity and cj_pressure");
  if (parsed.explosive.present && !jwl)
    material.fail("explosive", "[explosive] needs [eos] kind = \"jwl\" (the detonation products' EOS)");
  if (jwl && parsed.strength.kind != StrengthKind::None)
    material.fail("strength", "an explosive has no strength: use [strength] kind = \"none\"");
  // The CJ state lies on the Rayleigh line p = rho0 D^2 (1 - V), so its relative volume
  // V_CJ = 1 - p_CJ / (rho0 D^2) (the compression burn's reference, explosive_burn.hpp) must be positive.
  if (parsed.explosive.present) {
    const double D = parsed.explosive.detonation_velocity;
    const double limit = parsed.density * D * D;
    if (parsed.explosive.cj_pressure >= limit)
      material.table("explosive")
          .fail("cj_pressure", "must be below density * detonation_velocity^2 (" + format_number(limit) +
                                   " Pa), got " + format_number(parsed.explosive.cj_pressure) +
                                   ": the CJ state on the Rayleigh line p = rho0 D^2 (1 - V) needs V_CJ > 0");
  }
}

Material parse_material_keys(const TableReader& material) {

  Material out;
  out.density = material.number("density", Range::above(0));
  std::optional<ElasticConstants> elastic;
  if (auto table = material.optional_table("elastic")) elastic = parse_elastic(*table);
  const ElasticConstants* known = elastic ? &*elastic : nullptr;
  out.eos = parse_eos(material.table("eos"), known);
  out.strength = parse_strength(material.table("strength"), known);
  if (elastic) {
    out.shear_modulus = elastic->shear_modulus;
    out.youngs_modulus = elastic->youngs_modulus;
    out.poisson_ratio = elastic->poisson_ratio;
  }
  if (auto thermal = material.optional_table("thermal")) out.thermal = parse_thermal(*thermal);
  if (auto damage = material.optional_table("damage")) out.damage = parse_damage(*damage, known, out.strength);
  if (auto explosive = material.optional_table("explosive")) out.explosive = parse_explosive(*explosive);
  validate_material_combination(material, out);
  return out;
}

}  // namespace hvi::deck::detail
