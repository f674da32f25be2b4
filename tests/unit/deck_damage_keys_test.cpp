// [damage] of a material (docs/deck.md): every model's keys and defaults, the modifiers, and for every key
// and range the error at the right file, line, column and key.
#include <gtest/gtest.h>

#include <map>
#include <vector>

#include "hvi/deck/parser.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

// A material file whose [damage] table starts on line 12; its keys follow on lines 13, 14, ...
const char* const kSteel =
    "name = \"steel\"\n"
    "density = 7800\n"
    "[elastic]\n"
    "youngs_modulus = 210e9\n"
    "poisson_ratio = 0.3\n"
    "[eos]\n"
    "kind = \"linear\"\n"
    "bulk_modulus = 175e9\n"
    "[strength]\n"
    "kind = \"linear_hardening\"\n"
    "yield_stress = 1e9\n"
    "[damage]\n";
constexpr int kDamageHeaderLine = 12;

std::string joined(const std::vector<std::string>& damage_lines) {
  std::string text;
  for (const std::string& line : damage_lines) text += line + "\n";
  return text;
}

Material steel_with(const std::vector<std::string>& damage_lines) {
  return parse_material_file("steel.toml", memory_reader({{"steel.toml", kSteel + joined(damage_lines)}}));
}

struct Expected {
  int line;
  int column;
  std::string key;
  std::string message;  // a part of the message
};

void expect_error(const std::vector<std::string>& damage_lines, const Expected& expected,
                  const char* material = kSteel) {
  expect_input_error(
      [&] { parse_material_file("steel.toml", memory_reader({{"steel.toml", material + joined(damage_lines)}})); },
      {"steel.toml", expected.line, expected.column, expected.key, expected.message});
}

// Complete, valid key lines of every model (kind first).
const std::map<std::string, std::vector<std::string>> kValidKinds = {
    {"johnson_cook",
     {"kind = \"johnson_cook\"", "D1 = 0.05", "D2 = 0.8", "D3 = -0.44", "D4 = -0.046", "D5 = -2.9",
      "strain_rate_ref = 1.0", "T_melt = 1800", "T_room = 293"}},
    {"lemaitre", {"kind = \"lemaitre\"", "critical_damage = 0.35", "S = 60e6", "t = 0.75"}},
    {"rittel", {"kind = \"rittel\"", "critical_strain = 0.06", "fracture_energy = 250e6", "b = 1"}},
    {"cockcroft_latham", {"kind = \"cockcroft_latham\"", "critical_work = 1e9"}},
    {"hosford_coulomb", {"kind = \"hosford_coulomb\"", "a = 1.5", "b = 0.8", "c = 0.05", "n = 0.1"}}};

std::string key_of(const std::string& line) { return line.substr(0, line.find(' ')); }

// The lines of `kind` without `key`, then `line` last.
std::vector<std::string> kind_with(const std::string& kind, const std::string& line) {
  std::vector<std::string> lines;
  for (const std::string& valid : kValidKinds.at(kind))
    if (key_of(valid) != key_of(line)) lines.push_back(valid);
  lines.push_back(line);
  return lines;
}

// The error of `line` (the last of the table) is at its value: column of '=' + 2, 1-based.
Expected at_value_of_last(const std::vector<std::string>& lines, const std::string& message) {
  const std::string& line = lines.back();
  return {kDamageHeaderLine + static_cast<int>(lines.size()), static_cast<int>(line.find('=')) + 3,
          "damage." + key_of(line), message};
}

// ---------------------------------------------------------------- valid tables

TEST(DeckDamageKeys, JohnsonCookKeys) {
  const DamageParams d = steel_with(kValidKinds.at("johnson_cook")).damage;
  EXPECT_EQ(d.kind, DamageKind::JohnsonCook);
  EXPECT_EQ(d.D1, 0.05);
  EXPECT_EQ(d.D2, 0.8);
  EXPECT_EQ(d.D3, -0.44);
  EXPECT_EQ(d.D4, -0.046);
  EXPECT_EQ(d.D5, -2.9);
  EXPECT_EQ(d.strain_rate_ref, 1.0);
  EXPECT_EQ(d.T_melt, 1800.0);
  EXPECT_EQ(d.T_room, 293.0);
  EXPECT_EQ(d.critical_damage, 1.0);
  EXPECT_EQ(d.where.file, "steel.toml");
  EXPECT_EQ(d.where.line, kDamageHeaderLine);
  // D4, D5 and the references are optional (no rate or temperature term; references from strength).
  const DamageParams bare = steel_with({"kind = \"johnson_cook\"", "D1 = 0.2", "D2 = 0.248", "D3 = -3.275"}).damage;
  EXPECT_EQ(bare.D4, 0.0);
  EXPECT_EQ(bare.D5, 0.0);
  EXPECT_FALSE(bare.strain_rate_ref || bare.T_melt || bare.T_room);
}

TEST(DeckDamageKeys, LemaitreRittelCockcroftLathamHosfordCoulombKeys) {
  const DamageParams lemaitre = steel_with(kValidKinds.at("lemaitre")).damage;
  EXPECT_EQ(lemaitre.kind, DamageKind::Lemaitre);
  EXPECT_EQ(lemaitre.critical_damage, 0.35);
  EXPECT_EQ(lemaitre.S, 60e6);
  EXPECT_EQ(lemaitre.t, 0.75);
  EXPECT_EQ(steel_with({"kind = \"lemaitre\"", "S = 1e6", "t = 1"}).damage.critical_damage, 1.0);

  const DamageParams rittel =
      steel_with({"kind = \"rittel\"", "critical_strain = 0.06", "fracture_energy = 250e6"}).damage;
  EXPECT_EQ(rittel.kind, DamageKind::Rittel);
  EXPECT_EQ(rittel.critical_strain, 0.06);
  EXPECT_EQ(rittel.fracture_energy, 250e6);
  EXPECT_EQ(rittel.b, 1.0);  // Rittel's recommendation
  EXPECT_EQ(steel_with(kind_with("rittel", "b = 2")).damage.b, 2.0);

  const DamageParams cl = steel_with(kValidKinds.at("cockcroft_latham")).damage;
  EXPECT_EQ(cl.kind, DamageKind::CockcroftLatham);
  EXPECT_EQ(cl.critical_work, 1e9);

  const DamageParams hc = steel_with(kValidKinds.at("hosford_coulomb")).damage;
  EXPECT_EQ(hc.kind, DamageKind::HosfordCoulomb);
  EXPECT_EQ(hc.hc_a, 1.5);
  EXPECT_EQ(hc.hc_b, 0.8);
  EXPECT_EQ(hc.hc_c, 0.05);
  EXPECT_EQ(hc.hc_n, 0.1);
}

TEST(DeckDamageKeys, Modifiers) {
  std::vector<std::string> lines = kValidKinds.at("lemaitre");
  const DamageParams plain = steel_with(lines).damage;
  EXPECT_FALSE(plain.triaxiality_cutoff);
  EXPECT_EQ(plain.threshold_strain, 0.0);
  EXPECT_EQ(plain.coupling, 0.0);
  EXPECT_EQ(plain.initial_max, 0.0);
  EXPECT_FALSE(plain.spall_pressure);
  for (const char* line : {"triaxiality_cutoff = -0.3333", "threshold_strain = 0.1", "coupling = 0.3",
                           "initial_max = 0.1", "initial_length = 2e-3", "initial_seed = 7", "spall_pressure = -3e9"})
    lines.push_back(line);
  const DamageParams d = steel_with(lines).damage;
  EXPECT_EQ(d.triaxiality_cutoff, -0.3333);
  EXPECT_EQ(d.threshold_strain, 0.1);
  EXPECT_EQ(d.coupling, 0.3);
  EXPECT_EQ(d.initial_max, 0.1);
  EXPECT_EQ(d.initial_length, 2e-3);
  EXPECT_EQ(d.initial_seed, 7u);
  EXPECT_EQ(d.spall_pressure, -3e9);
}

// ---------------------------------------------------------------- kind and unknown keys

TEST(DeckDamageKeys, KindIsRequired) {
  expect_error({"D1 = 0.05"}, {kDamageHeaderLine, 1, "damage.kind", "missing required key 'kind'"});
  expect_error({"kidn = \"lemaitre\""}, {13, 1, "damage.kidn", "did you mean 'kind'?"});
}

TEST(DeckDamageKeys, UnknownKindWithDidYouMean) {
  expect_error({"kind = \"lemaitr\""}, {13, 8, "damage.kind", "unknown value 'lemaitr'; did you mean 'lemaitre'?"});
  expect_error({"kind = \"gurson\""},
               {13, 8, "damage.kind",
                "(allowed: johnson_cook, lemaitre, rittel, cockcroft_latham, hosford_coulomb)"});
}

TEST(DeckDamageKeys, UnknownKeyWithDidYouMean) {
  const auto lines = kind_with("lemaitre", "threshold_strian = 0.1");
  expect_error(lines, {17, 1, "damage.threshold_strian",
                       "unknown key 'threshold_strian' in 'damage' of material file 'steel.toml'; did you "
                       "mean 'threshold_strain'?"});
}

TEST(DeckDamageKeys, KeyOfAnotherModelIsNamedSo) {
  const auto lines = kind_with("johnson_cook", "S = 60e6");
  expect_error(lines, at_value_of_last(lines, "'S' is a key of damage kind 'lemaitre', not of 'johnson_cook'"));
  const auto b = kind_with("cockcroft_latham", "b = 1");
  expect_error(b, at_value_of_last(b, "'b' is a key of damage kind 'rittel' or 'hosford_coulomb', not of "
                                      "'cockcroft_latham'"));
}

// The crack-band keys belong to the strain-based models; eps_loc means nothing without h_ref.
TEST(DeckDamageKeys, RegularisationKeys) {
  std::vector<std::string> lines = kValidKinds.at("hosford_coulomb");
  lines.push_back("regularisation_length = 0.5e-3");
  lines.push_back("localisation_strain = 0.15");
  const DamageParams hc = steel_with(lines).damage;
  EXPECT_EQ(hc.regularisation_length, 0.5e-3);
  EXPECT_EQ(hc.localisation_strain, 0.15);
  const DamageParams plain = steel_with(kValidKinds.at("johnson_cook")).damage;
  EXPECT_EQ(plain.regularisation_length, 0.0);
  EXPECT_EQ(plain.localisation_strain, 0.0);

  const auto alone = kind_with("johnson_cook", "localisation_strain = 0.1");
  expect_error(alone, at_value_of_last(alone, "needs regularisation_length (the size the failure strain holds at)"));
  const auto negative = kind_with("johnson_cook", "localisation_strain = -0.1");
  expect_error(negative, at_value_of_last(negative, "must be >= 0, got -0.1"));
  const auto other = kind_with("lemaitre", "regularisation_length = 1e-3");
  expect_error(other, at_value_of_last(other, "'regularisation_length' is a key of damage kind 'johnson_cook' or "
                                              "'hosford_coulomb', not of 'lemaitre'"));
}

TEST(DeckDamageKeys, MissingRequiredKeys) {
  const std::map<std::string, std::vector<std::string>> required = {
      {"johnson_cook", {"D1", "D2", "D3"}},
      {"lemaitre", {"S", "t"}},
      {"rittel", {"critical_strain", "fracture_energy"}},
      {"cockcroft_latham", {"critical_work"}},
      {"hosford_coulomb", {"a", "b", "c", "n"}}};
  for (const auto& [kind, keys] : required) {
    for (const std::string& key : keys) {
      SCOPED_TRACE(kind + " without " + key);
      std::vector<std::string> lines;
      for (const std::string& line : kValidKinds.at(kind))
        if (key_of(line) != key) lines.push_back(line);
      expect_error(lines, {kDamageHeaderLine, 1, "damage." + key, "missing required key '" + key + "'"});
    }
  }
}

// ---------------------------------------------------------------- ranges and types

TEST(DeckDamageKeys, RangesOfTheModelKeys) {
  struct Case {
    std::string kind, line, message;
  };
  const std::vector<Case> cases = {
      {"johnson_cook", "D1 = \"high\"", "expected a number, got a string"},
      {"johnson_cook", "strain_rate_ref = 0", "must be > 0, got 0"},
      {"johnson_cook", "T_melt = -5", "must be > 0, got -5"},
      {"johnson_cook", "T_room = 0", "must be > 0, got 0"},
      {"johnson_cook", "T_melt = 250", "must be above T_room (293), got 250"},
      {"lemaitre", "critical_damage = 0", "must be in (0, 1], got 0"},
      {"lemaitre", "critical_damage = 1.5", "must be in (0, 1], got 1.5"},
      {"lemaitre", "S = 0", "must be > 0, got 0"},
      {"lemaitre", "t = -1", "must be > 0, got -1"},
      {"rittel", "critical_strain = -0.1", "must be >= 0, got -0.1"},
      {"rittel", "fracture_energy = 0", "must be > 0, got 0"},
      {"rittel", "b = 0", "must be > 0, got 0"},
      {"cockcroft_latham", "critical_work = -1e9", "must be > 0, got -1e+09"},
      {"johnson_cook", "minimum_failure_strain = 0", "must be > 0, got 0"},
      {"johnson_cook", "regularisation_length = 0", "must be > 0, got 0"},
      {"hosford_coulomb", "regularisation_length = -1e-3", "must be > 0, got -0.001"},
      {"hosford_coulomb", "a = 0.5", "must be >= 1, got 0.5"},
      {"hosford_coulomb", "b = 0", "must be > 0, got 0"},
      {"hosford_coulomb", "c = -0.1", "must be >= 0, got -0.1"},
      {"hosford_coulomb", "n = 0", "must be > 0, got 0"}};
  for (const Case& c : cases) {
    SCOPED_TRACE(c.kind + ": " + c.line);
    const auto lines = kind_with(c.kind, c.line);
    expect_error(lines, at_value_of_last(lines, c.message));
  }
}

TEST(DeckDamageKeys, RangesOfTheModifiers) {
  const std::vector<std::pair<std::string, std::string>> cases = {
      {"triaxiality_cutoff = \"low\"", "expected a number, got a string"},
      {"threshold_strain = -0.1", "must be >= 0, got -0.1"},
      {"coupling = -1", "must be >= 0, got -1"},
      {"initial_max = 1", "must be in [0, 1), got 1"},
      {"initial_max = -0.1", "must be in [0, 1), got -0.1"},
      {"initial_max = 0.35", "must be below critical_damage (0.35), got 0.35"},
      {"initial_length = -1e-3", "must be >= 0, got -0.001"},
      {"initial_length = 2e-3", "needs initial_max > 0 (the initial damage it spreads over grains)"},
      {"initial_seed = -1", "must be >= 0, got -1"},
      {"initial_seed = 3", "needs initial_max > 0 (the initial damage it draws)"},
      {"spall_pressure = 0", "must be < 0 (a tension), got 0"},
      {"spall_pressure = 3e9", "must be < 0 (a tension), got 3e+09"}};
  for (const auto& [line, message] : cases) {
    SCOPED_TRACE(line);
    const auto lines = kind_with("lemaitre", line);
    expect_error(lines, at_value_of_last(lines, message));
  }
}

// Johnson-Cook damage takes the references of rate* and T* from [damage], else from the strength law;
// with neither, the error names the missing key at the [damage] table.
TEST(DeckDamageKeys, JohnsonCookReferencesFromDamageOrStrength) {
  const std::vector<std::string> rate = {"kind = \"johnson_cook\"", "D1 = 0.05", "D2 = 0.8", "D3 = -0.44",
                                         "D4 = -0.046"};
  expect_error(rate, {kDamageHeaderLine, 1, "damage.strain_rate_ref", "with D4 != 0 needs strain_rate_ref"});
  auto with_rate = rate;
  with_rate.push_back("strain_rate_ref = 1");
  EXPECT_EQ(steel_with(with_rate).damage.strain_rate_ref, 1.0);
  const std::vector<std::string> temperature = {"kind = \"johnson_cook\"", "D1 = 0.05", "D2 = 0.8", "D3 = -0.44",
                                                "D5 = -2.9"};
  expect_error(temperature, {kDamageHeaderLine, 1, "damage.T_melt", "with D5 != 0 needs T_melt"});
  auto with_melt = temperature;
  with_melt.push_back("T_melt = 1800");
  EXPECT_EQ(steel_with(with_melt).damage.T_melt, 1800.0);
  // A Johnson-Cook strength law supplies both.
  const char* jc_steel =
      "name = \"steel\"\n"
      "density = 7800\n"
      "[elastic]\n"
      "youngs_modulus = 210e9\n"
      "poisson_ratio = 0.3\n"
      "[eos]\n"
      "kind = \"linear\"\n"
      "bulk_modulus = 175e9\n"
      "[strength]\n"
      "kind = \"johnson_cook\"\n"
      "A = 880e6\nB = 833e6\nn = 0.26\nC = 0.025\nm = 0.75\nT_melt = 1600\n"
      "[damage]\n";
  EXPECT_NO_THROW(parse_material_file(
      "steel.toml", memory_reader({{"steel.toml", jc_steel + joined({"kind = \"johnson_cook\"", "D1 = 0.05",
                                                                      "D2 = 0.8", "D3 = -0.44", "D4 = -0.046",
                                                                      "D5 = -2.9"})}})));
  expect_error({"kind = \"johnson_cook\"", "D1 = 0.05", "D2 = 0.8", "D3 = -0.44", "D5 = -2.9", "T_room = 1700"},
               {23, 10, "damage.T_room", "must be below the strength law's T_melt (1600), got 1700"}, jc_steel);
}

// A fluid (strength none, no [elastic]) never yields, so it cannot damage.
TEST(DeckDamageKeys, NeedsAMaterialWithStrength) {
  const char* gas =
      "name = \"gas\"\n"
      "density = 1.2\n"
      "[eos]\n"
      "kind = \"ideal_gas\"\n"
      "gamma = 1.4\n"
      "[strength]\n"
      "kind = \"none\"\n"
      "[damage]\n";
  expect_error({"kind = \"cockcroft_latham\"", "critical_work = 1e9"},
               {9, 8, "damage.kind", "[damage] needs a material with strength"}, gas);
}

// Inline in a deck's [[material]] the errors point into the deck.
TEST(DeckDamageKeys, InlineTableInADeck) {
  const std::string deck =
      "[run]\n"
      "end_time = 1e-5\n"
      "[[material]]\n"
      "name = \"steel\"\n"
      "density = 7800\n"
      "elastic = { shear_modulus = 80e9 }\n"
      "eos = { kind = \"linear\", bulk_modulus = 160e9 }\n"
      "strength = { kind = \"linear_hardening\", yield_stress = 1e9 }\n"
      "damage = { kind = \"rittel\", critical_strain = 0.06, fracture_energy = -1 }\n"
      "[[body]]\n"
      "name = \"bar\"\n"
      "material = \"steel\"\n"
      "spacing = 1e-3\n"
      "shape = { kind = \"sphere\", radius = 0.01 }\n";
  try {
    parse_deck("deck.toml", memory_reader({{"deck.toml", deck}}));
    ADD_FAILURE() << "no InputError";
  } catch (const InputError& error) {
    EXPECT_EQ(error.where().file, "deck.toml");
    EXPECT_EQ(error.where().line, 9);
    EXPECT_EQ(error.where().column, 71);
    EXPECT_EQ(error.key(), "damage.fracture_energy");
    EXPECT_NE(error.message().find("must be > 0, got -1"), std::string::npos) << error.message();
  }
}

}  // namespace
}  // namespace hvi::deck
