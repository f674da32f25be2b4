// LS-DYNA materials and equations of state as hvi materials (material_toml.hpp). Each keyword's
// cards follow the LS-DYNA keyword manual's field order; a field hvi has no equivalent for is an
// error when it is set to something other than its default, never silently dropped.
#include "material_toml.hpp"

#include <charconv>
#include <cmath>
#include <sstream>

namespace hvi::convert {

std::string toml_number(double value) {
  char buffer[64];
  const auto end = std::to_chars(buffer, buffer + sizeof buffer, value).ptr;
  std::string text(buffer, end);
  return text;  // "7800" and "2.1e+11" are both TOML numbers hvi reads as doubles
}

std::string toml_string(const std::string& text) {
  std::string out = "\"";
  for (const char c : text) {
    if (c == '"' || c == '\\') out += '\\';
    if (static_cast<unsigned char>(c) >= 0x20) out += c;
  }
  return out + "\"";
}

namespace {

using Table = std::vector<std::pair<std::string, std::string>>;  // key, TOML value

std::string inline_table(const Table& t) {
  std::string out = "{ ";
  for (std::size_t i = 0; i < t.size(); ++i) out += (i ? ", " : "") + t[i].first + " = " + t[i].second;
  return out + " }";
}

void require_default(const CardFields& f, const std::string& field, double fallback, const std::string& why) {
  if (f.given(field) && f.number(field) != fallback) f.fail(field, "is not supported: " + why);
}

struct Parts {
  double density = 0.0;
  Table elastic, eos, strength, thermal, damage, explosive;
};

// E and nu of the solid cards; nu within hvi's [0, 0.5).
void elastic_e_nu(const CardFields& f, Table& elastic) {
  if (!(f.number("E") > 0)) f.fail("E", "Young's modulus must be positive");
  if (!(f.number("PR") >= 0 && f.number("PR") < 0.5)) f.fail("PR", "Poisson's ratio must lie in [0, 0.5)");
  elastic = {{"youngs_modulus", toml_number(f.number("E"))}, {"poisson_ratio", toml_number(f.number("PR"))}};
}

double density_of(const CardFields& f) {
  if (!(f.number("RO") > 0)) f.fail("RO", "the density must be positive");
  return f.number("RO");
}

// *MAT_ELASTIC (001): MID RO E PR DA DB K.
void mat_elastic(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"MID"}, {"RO", Dim::Density}, {"E", Dim::Stress}, {"PR"}, {"DA"}, {"DB"}, {"K", Dim::Stress}},
                     u);
  m.density = density_of(f);
  elastic_e_nu(f, m.elastic);
  require_default(f, "DA", 0, "axial damping (hvi has none)");
  require_default(f, "DB", 0, "bending damping (hvi has none)");
  require_default(f, "K", 0, "the fluid option (hvi's fluids have [strength] kind = \"none\")");
  m.strength = {{"kind", toml_string("elastic")}};
}

// *MAT_PLASTIC_KINEMATIC (003): MID RO E PR SIGY ETAN BETA / SRC SRP FS VP. Isotropic hardening
// (BETA = 1) only; SRC, SRP make it hvi's Cowper-Symonds law with n = 1 (thesis 4.1.5).
void mat_plastic_kinematic(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"MID"}, {"RO", Dim::Density}, {"E", Dim::Stress}, {"PR"}, {"SIGY", Dim::Stress},
                            {"ETAN", Dim::Stress}, {"BETA"}}, u);
  const CardFields g(k, 1, {{"SRC", Dim::Rate}, {"SRP"}, {"FS"}, {"VP"}}, u);
  m.density = density_of(f);
  elastic_e_nu(f, m.elastic);
  const double e = f.number("E"), sigy = f.number("SIGY"), etan = f.number("ETAN");
  if (!(sigy >= 0)) f.fail("SIGY", "the yield stress must not be negative");
  if (!(etan >= 0 && etan < e)) f.fail("ETAN", "the tangent modulus must lie in [0, E)");
  if (f.number("BETA", 0) != 1.0)
    f.fail("BETA", "hvi hardens isotropically: give BETA = 1 (kinematic and mixed hardening are not supported)");
  if (g.number("FS") != 0) g.fail("FS", "is not supported: a failure strain (use [damage] or [fem] erosion in the deck)");
  require_default(g, "VP", 0, "the viscoplastic formulation");
  if (g.number("SRC") != 0 || g.number("SRP") != 0) {
    if (!(g.number("SRC") > 0)) g.fail("SRC", "must be positive with SRP");
    if (!(g.number("SRP") > 0)) g.fail("SRP", "must be positive with SRC");
    // sigma = (SIGY + E_p eps_p) (1 + (rate / SRC)^(1/SRP)), E_p = E ETAN / (E - ETAN).
    m.strength = {{"kind", toml_string("cowper_symonds")}, {"A", toml_number(sigy)},
                  {"B", toml_number(e * etan / (e - etan))}, {"n", "1"},
                  {"C", toml_number(g.number("SRC"))}, {"p", toml_number(g.number("SRP"))},
                  // MAT_003 does not soften with temperature: T* = T / 1e30 keeps (1 - T*^m) at 1.
                  {"m", "1"}, {"T_melt", "1e30"}};
  } else {
    m.strength = {{"kind", toml_string("linear_hardening")}, {"yield_stress", toml_number(sigy)},
                  {"tangent_modulus", toml_number(etan)}};
  }
}

// *MAT_JOHNSON_COOK (015): MID RO G E PR DTF VP RATEOP / A B N C M TM TR EPSO / CP PC SPALL IT D1
// D2 D3 D4 / D5 C2/P EROD EFMIN NUMINT. hvi: thesis 4.1.1-4.1.3 and the damage of 4.1.15.
void mat_johnson_cook(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"MID"}, {"RO", Dim::Density}, {"G", Dim::Stress}, {"E", Dim::Stress}, {"PR"},
                            {"DTF", Dim::Time}, {"VP"}, {"RATEOP"}}, u);
  const CardFields g(k, 1, {{"A", Dim::Stress}, {"B", Dim::Stress}, {"N"}, {"C"}, {"M"}, {"TM"}, {"TR"},
                            {"EPSO", Dim::Rate}}, u);
  const CardFields h(k, 2, {{"CP", Dim::SpecificHeat}, {"PC", Dim::Stress}, {"SPALL"}, {"IT"}, {"D1"}, {"D2"}, {"D3"},
                            {"D4"}}, u);
  const CardFields i(k, 3, {{"D5"}, {"C2/P"}, {"EROD"}, {"EFMIN"}, {"NUMINT"}}, u);
  m.density = density_of(f);
  if (!(f.number("G") > 0)) f.fail("G", "the shear modulus must be positive");
  m.elastic = {{"shear_modulus", toml_number(f.number("G"))}};
  // E is for shells in LS-DYNA; PR, when given, goes with G (hvi derives E from them).
  if (f.given("PR")) {
    if (!(f.number("PR") >= 0 && f.number("PR") < 0.5)) f.fail("PR", "Poisson's ratio must lie in [0, 0.5)");
    m.elastic.push_back({"poisson_ratio", toml_number(f.number("PR"))});
  }
  require_default(f, "DTF", 0, "a minimum time step for erosion (use [fem] erosion time_step in the deck)");
  require_default(f, "VP", 0, "the viscoplastic formulation");
  require_default(f, "RATEOP", 0, "rate forms other than the log form");
  if (!(g.number("TM") > g.number("TR"))) g.fail("TM", "the melting temperature must lie above TR");
  if (!(g.number("EPSO", 1.0) > 0)) g.fail("EPSO", "the reference strain rate must be positive");
  m.strength = {{"kind", toml_string("johnson_cook")}, {"A", toml_number(g.number("A"))},
                {"B", toml_number(g.number("B"))}, {"n", toml_number(g.number("N"))},
                {"C", toml_number(g.number("C"))}, {"m", toml_number(g.number("M", 1.0))},
                {"T_melt", toml_number(g.number("TM"))}, {"T_room", toml_number(g.number("TR"))},
                {"strain_rate_ref", toml_number(g.number("EPSO", 1.0))}};
  if (!(h.number("CP") > 0)) h.fail("CP", "the specific heat must be positive");
  m.thermal = {{"specific_heat", toml_number(h.number("CP"))}};
  require_default(h, "PC", 0, "a pressure cutoff (hvi's damage takes the tension)");
  require_default(h, "IT", 0, "the plastic strain iteration option (hvi iterates always)");
  require_default(i, "C2/P", 0, "the rate form of C2/P");
  require_default(i, "EROD", 0, "EROD (hvi's failed FE elements erode by [fem] erosion)");
  require_default(i, "NUMINT", 0, "NUMINT");
  const bool damage = h.number("D1") != 0 || h.number("D2") != 0 || h.number("D3") != 0 || h.number("D4") != 0 ||
                      i.number("D5") != 0;
  if (damage) {
    m.damage = {{"kind", toml_string("johnson_cook")}, {"D1", toml_number(h.number("D1"))},
                {"D2", toml_number(h.number("D2"))}, {"D3", toml_number(h.number("D3"))},
                {"D4", toml_number(h.number("D4"))}, {"D5", toml_number(i.number("D5"))}};
    if (i.number("EFMIN") > 0) m.damage.push_back({"minimum_failure_strain", toml_number(i.number("EFMIN"))});
  }
}

// *MAT_HIGH_EXPLOSIVE_BURN (008): MID RO D PCJ BETA K G SIGY; BETA 0: both burns, 1: compression
// (beta) burn only, 2: programmed burn only (thesis 4.1.3).
void mat_high_explosive_burn(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"MID"}, {"RO", Dim::Density}, {"D", Dim::Velocity}, {"PCJ", Dim::Stress}, {"BETA"},
                            {"K", Dim::Stress}, {"G", Dim::Stress}, {"SIGY", Dim::Stress}}, u);
  m.density = density_of(f);
  const int beta = static_cast<int>(f.integer("BETA", 0));
  if (beta < 0 || beta > 2) f.fail("BETA", "must be 0 (both burns), 1 (compression) or 2 (programmed)");
  require_default(f, "K", 0, "the explosive's bulk modulus for BETA = 2 with strength");
  require_default(f, "G", 0, "the explosive's strength (hvi's explosives have [strength] kind = \"none\")");
  require_default(f, "SIGY", 0, "the explosive's strength (hvi's explosives have [strength] kind = \"none\")");
  static const char* burns[] = {"both", "compression", "programmed"};
  m.explosive = {{"detonation_velocity", toml_number(f.number("D"))}, {"cj_pressure", toml_number(f.number("PCJ"))},
                 {"burn", toml_string(burns[beta])}};
  m.strength = {{"kind", toml_string("none")}};
}

// *EOS_GRUNEISEN: EOSID C S1 S2 S3 GAMAO A E0 / V0 (thesis 2.4.12).
void eos_gruneisen(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"EOSID"}, {"C", Dim::Velocity}, {"S1"}, {"S2"}, {"S3"}, {"GAMAO"}, {"A"},
                            {"E0", Dim::Stress}}, u);
  const CardFields g(k, 1, {{"V0"}}, u);
  require_default(f, "E0", 0, "an initial internal energy (use [[initial]] internal_energy in the deck)");
  if (g.given("V0") && g.number("V0") != 0 && g.number("V0") != 1)
    g.fail("V0", "is not supported: the initial relative volume must be 1");
  m.eos = {{"kind", toml_string("mie_gruneisen")}, {"c0", toml_number(f.number("C"))}, {"s1", toml_number(f.number("S1"))},
           {"s2", toml_number(f.number("S2"))}, {"s3", toml_number(f.number("S3"))},
           {"gamma0", toml_number(f.number("GAMAO"))}, {"a", toml_number(f.number("A"))}};
}

// *EOS_JWL: EOSID A B R1 R2 OMEG E0 VO (thesis 4.1.27).
void eos_jwl(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"EOSID"}, {"A", Dim::Stress}, {"B", Dim::Stress}, {"R1"}, {"R2"}, {"OMEG"},
                            {"E0", Dim::Stress}, {"VO"}}, u);
  if (f.given("VO") && f.number("VO") != 1) f.fail("VO", "is not supported: the initial relative volume must be 1");
  m.eos = {{"kind", toml_string("jwl")}, {"A", toml_number(f.number("A"))}, {"B", toml_number(f.number("B"))},
           {"R1", toml_number(f.number("R1"))}, {"R2", toml_number(f.number("R2"))},
           {"omega", toml_number(f.number("OMEG"))}, {"E0", toml_number(f.number("E0"))}};
}

// *EOS_LINEAR_POLYNOMIAL: EOSID C0 C1 C2 C3 C4 C5 C6 / E0 V0. hvi has its two special cases: a
// linear solid (C1 = K, the rest 0) and an ideal gas (C4 = C5 = gamma - 1, the rest 0).
void eos_linear_polynomial(const Keyword& k, const Units& u, Parts& m) {
  const CardFields f(k, 0, {{"EOSID"}, {"C0", Dim::Stress}, {"C1", Dim::Stress}, {"C2", Dim::Stress},
                            {"C3", Dim::Stress}, {"C4"}, {"C5"}, {"C6"}}, u);
  const CardFields g(k, 1, {{"E0", Dim::Stress}, {"V0"}}, u);
  require_default(g, "E0", 0, "an initial internal energy (use [[initial]] internal_energy in the deck)");
  if (g.given("V0") && g.number("V0") != 0 && g.number("V0") != 1)
    g.fail("V0", "is not supported: the initial relative volume must be 1");
  for (const char* c : {"C0", "C2", "C3", "C6"})
    require_default(f, c, 0, "hvi takes a linear solid (C1 only) or an ideal gas (C4 = C5 only)");
  const double c1 = f.number("C1"), c4 = f.number("C4"), c5 = f.number("C5");
  if (c1 != 0 && c4 == 0 && c5 == 0) {
    if (!(c1 > 0)) f.fail("C1", "the bulk modulus must be positive");
    m.eos = {{"kind", toml_string("linear")}, {"bulk_modulus", toml_number(c1)}};
  } else if (c1 == 0 && c4 > 0 && c4 == c5) {
    m.eos = {{"kind", toml_string("ideal_gas")}, {"gamma", toml_number(c4 + 1)}};
  } else {
    f.fail("C1", "is not supported with these C4, C5: hvi takes a linear solid (C1 only) or an ideal gas (C4 = C5)");
  }
}

}  // namespace

MaterialEntry material_entry(const std::string& name, const Keyword& material, const Keyword* eos, const Units& units) {
  Parts m;
  const std::string& n = material.name;
  bool needs_eos = true;
  if (n == "*MAT_ELASTIC" || n == "*MAT_001") {
    mat_elastic(material, units, m);
    needs_eos = false;
  } else if (n == "*MAT_PLASTIC_KINEMATIC" || n == "*MAT_003") {
    mat_plastic_kinematic(material, units, m);
    needs_eos = false;
  } else if (n == "*MAT_JOHNSON_COOK" || n == "*MAT_015") {
    mat_johnson_cook(material, units, m);
  } else if (n == "*MAT_HIGH_EXPLOSIVE_BURN" || n == "*MAT_008") {
    mat_high_explosive_burn(material, units, m);
  } else {
    throw InputError(material.where, n,
                     "is not supported: *MAT_ELASTIC, *MAT_PLASTIC_KINEMATIC, *MAT_JOHNSON_COOK and "
                     "*MAT_HIGH_EXPLOSIVE_BURN are");
  }
  if (eos) {
    if (!needs_eos)
      throw InputError(eos->where, eos->name, n + " takes no equation of state (its part's EOSID must be 0)");
    if (eos->name == "*EOS_GRUNEISEN") eos_gruneisen(*eos, units, m);
    else if (eos->name == "*EOS_JWL") eos_jwl(*eos, units, m);
    else if (eos->name == "*EOS_LINEAR_POLYNOMIAL") eos_linear_polynomial(*eos, units, m);
    else
      throw InputError(eos->where, eos->name,
                       "is not supported: *EOS_GRUNEISEN, *EOS_JWL and *EOS_LINEAR_POLYNOMIAL are");
  } else if (needs_eos) {
    throw InputError(material.where, n, "needs an equation of state: give its part an EOSID");
  } else {
    m.eos = {{"kind", toml_string("linear")}};  // K = E / (3 (1 - 2 nu)), as LS-DYNA's solids without an EOS
  }
  MaterialEntry out;
  out.density = m.density;
  out.explosive = !m.explosive.empty();
  std::ostringstream toml;
  toml << "[[material]]\n# " << n << " " << material.where.file << ":" << material.where.line << "\n"
       << "name = " << toml_string(name) << "\ndensity = " << toml_number(m.density) << "\n";
  if (!m.elastic.empty()) toml << "elastic = " << inline_table(m.elastic) << "\n";
  toml << "eos = " << inline_table(m.eos) << "\n";
  toml << "strength = " << inline_table(m.strength) << "\n";
  if (!m.thermal.empty()) toml << "thermal = " << inline_table(m.thermal) << "\n";
  if (!m.damage.empty()) toml << "damage = " << inline_table(m.damage) << "\n";
  if (!m.explosive.empty()) toml << "explosive = " << inline_table(m.explosive) << "\n";
  out.toml = toml.str();
  return out;
}

}  // namespace hvi::convert
