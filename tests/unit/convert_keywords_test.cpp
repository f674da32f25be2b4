// hvi convert's keyword reading and deck writing (docs/convert.md), against hand-worked values of
// the LS-DYNA fields; every converted deck is parsed by hvi's own deck parser.
#include <gtest/gtest.h>

#include <fstream>

#include "hvi/convert/convert_command.hpp"
#include "hvi/convert/keyword_file.hpp"
#include "hvi/deck/parser.hpp"
#include "test_support.hpp"

namespace {

using hvi::convert::convert_keywords;
using hvi::convert::parse_keyword_text;

// A one-part FE model (one hexahedron) around the given material, EOS and extra cards.
std::string one_hex_deck(const std::string& cards, int eos = 0) {
  return "*KEYWORD\n*CONTROL_TERMINATION\n1e-5\n*PART\nblock\n1,1,1," + std::to_string(eos) +
         "\n*SECTION_SOLID\n1,1\n*NODE\n1,0,0,0\n2,1e-3,0,0\n3,1e-3,1e-3,0\n4,0,1e-3,0\n5,0,0,1e-3\n6,1e-3,0,1e-3\n"
         "7,1e-3,1e-3,1e-3\n8,0,1e-3,1e-3\n*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n" +
         cards + "*END\n";
}

hvi::convert::ConvertedDeck convert_text(const std::string& text, const std::string& units = "m-s-kg") {
  return convert_keywords(parse_keyword_text(text, "model.k"), "model.k", "model", units);
}

// The converted deck parses as an hvi deck (its geometry files written next to it).
hvi::deck::Model parse_converted(const hvi::convert::ConvertedDeck& deck, const std::string& name) {
  const std::string dir = hvi::test::scratch_dir("convert_" + name);
  for (const auto& [file, text] : deck.files) hvi::test::write_text_file(dir + "/" + file, text);
  return hvi::test::parse_deck_text(dir, "model.toml", deck.toml);
}

std::string error_of(const std::string& text, const std::string& units = "m-s-kg") {
  try {
    convert_text(text, units);
  } catch (const hvi::InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ConvertKeywordFile, CardsCommentsAndKeywordNames) {
  const auto keywords = parse_keyword_text("$ header\n*keyword\n*Node\n$ nid x\n1,0,0,0\n\n2,1,0,0\n*END\n*NODE\n3\n",
                                           "a.k");
  ASSERT_EQ(keywords.size(), 2u);
  EXPECT_EQ(keywords[1].name, "*NODE");
  ASSERT_EQ(keywords[1].cards.size(), 2u) << "comments and blank lines are no cards; *END ends the file";
  EXPECT_EQ(keywords[1].cards[1].text, "2,1,0,0");
  EXPECT_EQ(keywords[1].cards[1].where.line, 7);
}

TEST(ConvertKeywordFile, DataBeforeTheFirstKeywordIsAnError) {
  EXPECT_THROW(parse_keyword_text("1,2,3\n*NODE\n", "a.k"), hvi::InputError);
}

TEST(ConvertUnits, FieldsAreScaledInTheirDecimalText) {
  // mm-ms-kg: stress in GPa, density in kg/mm^3, lengths in mm; the SI values come out exact.
  const auto deck = convert_text(
      "*KEYWORD\n*CONTROL_TERMINATION\n0.006\n*PART\nblock\n1,1,1\n*SECTION_SOLID\n1,1\n*MAT_PLASTIC_KINEMATIC\n"
      "1,7.8e-6,210.0,0.33,1.5E-1,2.1,1\n*NODE\n1,0,0,0\n2,1.5,0,0\n3,1.5,1.5,0\n4,0,1.5,0\n5,0,0,1.5\n6,1.5,0,1.5\n"
      "7,1.5,1.5,1.5\n8,0,1.5,1.5\n*ELEMENT_SOLID\n1,1,1,2,3,4,5,6,7,8\n*END\n",
      "mm-ms-kg");
  EXPECT_NE(deck.toml.find("end_time = 6e-06"), std::string::npos) << deck.toml;
  EXPECT_NE(deck.toml.find("density = 7800\n"), std::string::npos) << deck.toml;
  EXPECT_NE(deck.toml.find("youngs_modulus = 2.1e+11"), std::string::npos) << deck.toml;
  EXPECT_NE(deck.toml.find("yield_stress = 1.5e+08, tangent_modulus = 2.1e+09"), std::string::npos) << deck.toml;
  ASSERT_EQ(deck.files.size(), 1u);
  EXPECT_NE(deck.files[0].second.find("2,0.0015,0,0\n"), std::string::npos) << deck.files[0].second;
  EXPECT_NE(deck.toml.find("spacing = 0.0015 "), std::string::npos) << "the mean element edge";
  const hvi::deck::Model model = parse_converted(deck, "units");
  EXPECT_EQ(model.materials[0].density, 7800.0);
}

TEST(ConvertMaterials, PlasticKinematicWithRateIsCowperSymonds) {
  // sigma = (SIGY + E_p eps_p)(1 + (rate/SRC)^(1/SRP)), E_p = E ETAN / (E - ETAN) = 2e11 x 1e9 / 1.99e11.
  const auto deck = convert_text(one_hex_deck("*MAT_PLASTIC_KINEMATIC\n1,7800,2e11,0.3,4e8,1e9,1\n40.4,5\n"));
  EXPECT_NE(deck.toml.find("kind = \"cowper_symonds\", A = 4e+08, B = 1005025125.6281407, n = 1, C = 40.4, p = 5, m = 1, T_melt = 1e30"),
            std::string::npos)
      << deck.toml;
  parse_converted(deck, "cowper_symonds");
}

TEST(ConvertMaterials, JohnsonCookWithGruneisenAndDamage) {
  const auto deck = convert_text(one_hex_deck(
      "*MAT_JOHNSON_COOK\n1,8960,46e9,,0.34\n90e6,292e6,0.31,0.025,1.09,1356,293,1.0\n383,,,,0.54,4.89,-3.03,0.014\n"
      "1.12,,,0.05\n*EOS_GRUNEISEN\n3,3940,1.489,,,2.02,0.47\n",
      3));
  for (const char* part : {"elastic = { shear_modulus = 4.6e+10, poisson_ratio = 0.34 }",
                           "eos = { kind = \"mie_gruneisen\", c0 = 3940, s1 = 1.489, s2 = 0, s3 = 0, gamma0 = 2.02, a = 0.47 }",
                           "A = 9e+07, B = 2.92e+08, n = 0.31, C = 0.025, m = 1.09, T_melt = 1356, T_room = 293",
                           "thermal = { specific_heat = 383 }",
                           "D1 = 0.54, D2 = 4.89, D3 = -3.03, D4 = 0.014, D5 = 1.12, minimum_failure_strain = 0.05"})
    EXPECT_NE(deck.toml.find(part), std::string::npos) << part << "\n" << deck.toml;
  const hvi::deck::Model model = parse_converted(deck, "johnson_cook");
  EXPECT_EQ(model.materials[0].damage.kind, hvi::deck::DamageKind::JohnsonCook);
  EXPECT_EQ(model.materials[0].damage.minimum_failure_strain, 0.05);
}

TEST(ConvertMaterials, LinearPolynomialSpecialCases) {
  const std::string solid = one_hex_deck("*MAT_ELASTIC\n1,2700,70e9,0.33\n", 0);
  EXPECT_NE(convert_text(solid).toml.find("eos = { kind = \"linear\" }"), std::string::npos);
  EXPECT_NE(error_of(one_hex_deck("*MAT_ELASTIC\n1,2700,70e9,0.33\n*EOS_LINEAR_POLYNOMIAL\n2,,70e9\n", 2))
                .find("*MAT_ELASTIC takes no equation of state"),
            std::string::npos);
  const std::string jc = "*MAT_JOHNSON_COOK\n1,2700,26e9,,0.33\n3e8,1e8,0.3,0.01,1,900,293,1\n900\n";
  const auto gas = convert_text(one_hex_deck(jc + "*EOS_LINEAR_POLYNOMIAL\n2,0,0,0,0,0.4,0.4\n", 2));
  EXPECT_NE(gas.toml.find("eos = { kind = \"ideal_gas\", gamma = 1.4 }"), std::string::npos) << gas.toml;
  const auto bulk = convert_text(one_hex_deck(jc + "*EOS_LINEAR_POLYNOMIAL\n2,0,76e9\n", 2));
  EXPECT_NE(bulk.toml.find("eos = { kind = \"linear\", bulk_modulus = 7.6e+10 }"), std::string::npos) << bulk.toml;
  const std::string message = error_of(one_hex_deck(jc + "*EOS_LINEAR_POLYNOMIAL\n2,0,76e9,1e9\n", 2));
  // In a comma-separated card the column is where the field starts: "2,0,76e9,1e9" has C2 at 10.
  EXPECT_NE(message.find("model.k:25:10: error: '*EOS_LINEAR_POLYNOMIAL C2'"), std::string::npos) << message;
}

TEST(ConvertConditions, SpinAxisIsNormalisedAndPartsWithoutContactDoNotMeet) {
  const auto deck = convert_text(one_hex_deck(
      "*MAT_ELASTIC\n1,7800,2e11,0.3\n*INITIAL_VELOCITY_GENERATION\n1,2,100,1,2,3\n0.5e-3,0.5e-3,0,0,0,2\n"
      "*PART\nother\n2,1,1\n*NODE\n11,0,0,2e-3\n12,1e-3,0,2e-3\n13,1e-3,1e-3,2e-3\n14,0,1e-3,2e-3\n15,0,0,3e-3\n"
      "16,1e-3,0,3e-3\n17,1e-3,1e-3,3e-3\n18,0,1e-3,3e-3\n*ELEMENT_SOLID\n2,2,11,12,13,14,15,16,17,18\n"));
  EXPECT_NE(deck.toml.find("velocity = [1, 2, 3]\nangular_velocity = [0, 0, 100]\ncenter = [5e-04, 5e-04, 0]"),
            std::string::npos)
      << deck.toml;
  EXPECT_NE(deck.toml.find("bodies = [\"block\", \"other\"]\nkind = \"none\""), std::string::npos) << deck.toml;
  const hvi::deck::Model model = parse_converted(deck, "spin");
  ASSERT_EQ(model.initials.size(), 1u);
  EXPECT_EQ((*model.initials[0].angular_velocity)[2], 100.0);
}

TEST(ConvertConditions, ExplosiveBurnModes) {
  for (const auto& [beta, burn] : std::vector<std::pair<int, std::string>>{{0, "both"}, {1, "compression"}, {2, "programmed"}}) {
    const auto deck = convert_text(one_hex_deck("*MAT_HIGH_EXPLOSIVE_BURN\n1,1717,7980,29.5e9," + std::to_string(beta) +
                                                "\n*EOS_JWL\n4,524e9,7.67e9,4.2,1.1,0.34,8.7e9,1\n*INITIAL_DETONATION\n"
                                                "1,0,0,0,2e-6\n",
                                                4));
    EXPECT_NE(deck.toml.find("burn = \"" + burn + "\""), std::string::npos) << deck.toml;
    EXPECT_NE(deck.toml.find("body = \"block\"\npoint = [0, 0, 0]\ntime = 2e-06"), std::string::npos) << deck.toml;
  }
}

TEST(ConvertErrors, FixedWidthFieldsAreNamedWithTheirColumn) {
  // BETA is the 7th field of 10 columns: column 61.
  const std::string message = error_of(one_hex_deck("*MAT_PLASTIC_KINEMATIC\n" + std::string("         1      7800     2e+11       0.3       4e8       0.0       0.0\n")));
  EXPECT_NE(message.find("model.k:21:61: error: '*MAT_PLASTIC_KINEMATIC BETA'"), std::string::npos) << message;
  EXPECT_NE(error_of(one_hex_deck("*MAT_PLASTIC_KINEMATIC\n1,7800,2e11,0.3,4e8,0,1\n,,0.2\n")).find("FS': is not supported"),
            std::string::npos);
  EXPECT_NE(error_of(one_hex_deck("*MAT_NULL\n1,1000\n")).find("*MAT_NULL': is not supported"), std::string::npos);
  EXPECT_NE(error_of(one_hex_deck("*MAT_ELASTIC\n1,7800,2e11,0.3\n*SECTION_SOLID\n1,2\n")).find("section 1 is defined twice"),
            std::string::npos);
}

}  // namespace
