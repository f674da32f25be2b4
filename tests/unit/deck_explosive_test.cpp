// Explosives in a deck (docs/deck.md: [eos] kind = "jwl", [explosive], [[detonation]]): what a valid
// explosive parses to, and every key, range and combination error at its file, line and column.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>

#include "hvi/deck/parser.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

// A valid deck with a Comp B charge (thesis 4.1.3); the tests change one line of it (line numbers
// as in this literal, from its second line on).
const char* const kCharge = R"(
[run]
end_time = 1e-5

[[material]]
name = "comp_b"
density = 1730
eos = { kind = "jwl", A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0.78, omega = 0.346, E0 = 9.35e9 }
explosive = { detonation_velocity = 8250, cj_pressure = 29.2e9 }
strength = { kind = "none" }

[[body]]
name = "charge"
material = "comp_b"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [0.01, 0.01, 0.08] }

[[detonation]]
body = "charge"
point = [0.005, 0.005, 0]
time = 1e-6
)";

// kCharge with its lines `first` to `last` replaced by `text` (which may hold several lines).
std::string charge_with(int first, int last, const std::string& text) {
  std::string deck = std::string(kCharge).substr(1);
  std::size_t begin = 0;
  for (int line = 1; line < first; ++line) begin = deck.find('\n', begin) + 1;
  std::size_t end = begin;
  for (int line = first; line < last; ++line) end = deck.find('\n', end) + 1;
  return deck.replace(begin, deck.find('\n', end) - begin, text);
}

std::string charge_with(int number, const std::string& text) { return charge_with(number, number, text); }

// The Comp B of kCharge (lines 6 to 9) taken from an include file instead.
std::string charge_including(const std::string& include) {
  return charge_with(6, 9, "include = \"" + include + "\"");
}

struct Expected {
  std::string file;
  int line;
  int column;
  std::string key;
  std::string message;  // a part of the message
};

void expect_error(const Files& files, const Expected& expected) {
  expect_input_error([&] { parse_deck("deck.toml", memory_reader(files)); },
                     {expected.file, expected.line, expected.column, expected.key, expected.message});
}

void expect_deck_error(const std::string& deck, const Expected& expected) {
  expect_error({{"deck.toml", deck}}, expected);
}

Model parse_text(const std::string& deck) { return parse_deck("deck.toml", memory_reader({{"deck.toml", deck}})); }

TEST(DeckExplosive, ChargeParses) {
  const Model model = parse_text(std::string(kCharge).substr(1));
  const Material& m = model.materials.at(0);
  EXPECT_EQ(m.eos.kind, EosKind::Jwl);
  EXPECT_DOUBLE_EQ(m.eos.jwl_A, 497e9);
  EXPECT_DOUBLE_EQ(m.eos.jwl_B, 3.42e9);
  EXPECT_DOUBLE_EQ(m.eos.R1, 4.04);
  EXPECT_DOUBLE_EQ(m.eos.R2, 0.78);
  EXPECT_DOUBLE_EQ(m.eos.omega, 0.346);
  EXPECT_DOUBLE_EQ(m.eos.E0, 9.35e9);
  EXPECT_TRUE(m.explosive.present);
  EXPECT_DOUBLE_EQ(m.explosive.detonation_velocity, 8250);
  EXPECT_DOUBLE_EQ(m.explosive.cj_pressure, 29.2e9);
  EXPECT_EQ(m.explosive.burn, BurnMode::Both);  // the default
  EXPECT_EQ(m.explosive.where.line, 8);
  EXPECT_EQ(m.explosive.where.column, 13);
  EXPECT_EQ(m.strength.kind, StrengthKind::None);
  ASSERT_EQ(model.detonations.size(), 1u);
  EXPECT_EQ(model.detonations[0].body, 0);
  EXPECT_EQ(model.detonations[0].point, (Vec3{0.005, 0.005, 0}));
  EXPECT_DOUBLE_EQ(model.detonations[0].time, 1e-6);
}

TEST(DeckExplosive, BurnModes) {
  const auto burn = [](const std::string& mode) {
    return parse_text(charge_with(8, "explosive = { detonation_velocity = 8250, cj_pressure = 29.2e9, burn = \"" +
                                         mode + "\" }"))
        .materials.at(0)
        .explosive.burn;
  };
  EXPECT_EQ(burn("both"), BurnMode::Both);
  EXPECT_EQ(burn("programmed"), BurnMode::Programmed);
  EXPECT_EQ(burn("compression"), BurnMode::Compression);
}

TEST(DeckExplosive, UnknownBurnModeWithHint) {
  expect_deck_error(
      charge_with(8, "explosive = { detonation_velocity = 8250, cj_pressure = 29.2e9, burn = \"programed\" }"),
      {"deck.toml", 8, 72, "explosive.burn",
       "unknown value 'programed'; did you mean 'programmed'? (allowed: both, programmed, compression)"});
}

TEST(DeckExplosive, UnknownExplosiveKeyWithHint) {
  expect_deck_error(charge_with(8, "explosive = { detonation_velocty = 8250, cj_pressure = 29.2e9 }"),
                    {"deck.toml", 8, 15, "explosive.detonation_velocty", "did you mean 'detonation_velocity'?"});
}

TEST(DeckExplosive, MissingDetonationVelocity) {
  expect_deck_error(charge_with(8, "explosive = { cj_pressure = 29.2e9 }"),
                    {"deck.toml", 8, 13, "explosive.detonation_velocity",
                     "missing required key 'detonation_velocity'"});
}

TEST(DeckExplosive, DetonationVelocityMustBePositive) {
  expect_deck_error(charge_with(8, "explosive = { detonation_velocity = 0, cj_pressure = 29.2e9 }"),
                    {"deck.toml", 8, 37, "explosive.detonation_velocity", "must be > 0, got 0"});
}

TEST(DeckExplosive, CjPressureMustBePositive) {
  expect_deck_error(charge_with(8, "explosive = { detonation_velocity = 8250, cj_pressure = -1e9 }"),
                    {"deck.toml", 8, 57, "explosive.cj_pressure", "must be > 0, got -1e+09"});
}

// rho0 D^2 = 1730 * 8250^2 = 1.17748e11 Pa: a CJ pressure above it puts V_CJ below zero.
TEST(DeckExplosive, CjPressureMustBeBelowTheRayleighLimit) {
  expect_deck_error(charge_with(8, "explosive = { detonation_velocity = 8250, cj_pressure = 1.2e11 }"),
                    {"deck.toml", 8, 57, "explosive.cj_pressure",
                     "must be below density * detonation_velocity^2 (1.17748e+11 Pa), got 1.2e+11"});
}

TEST(DeckExplosive, JwlMissingKey) {
  expect_deck_error(
      charge_with(7, "eos = { kind = \"jwl\", A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0.78, omega = 0.346 }"),
      {"deck.toml", 7, 7, "eos.E0", "missing required key 'E0'"});
}

TEST(DeckExplosive, JwlMisspeltKeyWithHint) {
  expect_deck_error(
      charge_with(7, "eos = { kind = \"jwl\", A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0.78, omgea = 0.346, E0 = 9.35e9 }"),
      {"deck.toml", 7, 68, "eos.omgea", "did you mean 'omega'?"});
}

TEST(DeckExplosive, JwlConstantsMustBePositive) {
  const std::string head = "eos = { kind = \"jwl\", ";
  expect_deck_error(charge_with(7, head + "A = 0, B = 3.42e9, R1 = 4.04, R2 = 0.78, omega = 0.346, E0 = 9.35e9 }"),
                    {"deck.toml", 7, 27, "eos.A", "must be > 0, got 0"});
  expect_deck_error(charge_with(7, head + "A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0, omega = 0.346, E0 = 9.35e9 }"),
                    {"deck.toml", 7, 62, "eos.R2", "must be > 0, got 0"});
  expect_deck_error(charge_with(7, head + "A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0.78, omega = -0.1, E0 = 9.35e9 }"),
                    {"deck.toml", 7, 76, "eos.omega", "must be > 0, got -0.1"});
  expect_deck_error(charge_with(7, head + "A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 0.78, omega = 0.346, E0 = 0 }"),
                    {"deck.toml", 7, 88, "eos.E0", "must be > 0, got 0"});
}

TEST(DeckExplosive, JwlBMustBeBelowA) {
  expect_deck_error(
      charge_with(7, "eos = { kind = \"jwl\", A = 497e9, B = 600e9, R1 = 4.04, R2 = 0.78, omega = 0.346, E0 = 9.35e9 }"),
      {"deck.toml", 7, 38, "eos.B", "must be smaller than A (4.97e+11), got 6e+11"});
}

TEST(DeckExplosive, JwlR2MustBeBelowR1) {
  expect_deck_error(
      charge_with(7, "eos = { kind = \"jwl\", A = 497e9, B = 3.42e9, R1 = 4.04, R2 = 4.5, omega = 0.346, E0 = 9.35e9 }"),
      {"deck.toml", 7, 62, "eos.R2", "must be smaller than R1 (4.04), got 4.5"});
}

TEST(DeckExplosive, JwlNeedsExplosiveTable) {
  expect_deck_error(charge_with(8, ""), {"deck.toml", 4, 1, "material.explosive",
                                         "an explosive (eos kind \"jwl\") needs an [explosive] table"});
}

TEST(DeckExplosive, ExplosiveTableNeedsJwl) {
  expect_deck_error(charge_with(7, "eos = { kind = \"mie_gruneisen\", c0 = 2000, s1 = 1.5, gamma0 = 1 }"),
                    {"deck.toml", 8, 13, "material.explosive", "[explosive] needs [eos] kind = \"jwl\""});
}

TEST(DeckExplosive, ExplosiveHasNoStrength) {
  expect_deck_error(charge_with(9, "elastic = { shear_modulus = 1e9 }\nstrength = { kind = \"elastic\" }"),
                    {"deck.toml", 10, 12, "material.strength", "an explosive has no strength"});
}

TEST(DeckExplosive, DetonationTimeMustNotBeNegative) {
  expect_deck_error(charge_with(20, "time = -1e-6"),
                    {"deck.toml", 20, 8, "detonation.time", "must be >= 0, got -1e-06"});
}

// The combination check points into an included material file.
TEST(DeckExplosive, CjPressureErrorInIncludedFile) {
  const std::string material = std::string(R"(
density = 1730
[eos]
kind = "jwl"
A = 497e9
B = 3.42e9
R1 = 4.04
R2 = 0.78
omega = 0.346
E0 = 9.35e9
[explosive]
detonation_velocity = 8250
cj_pressure = 2e11
[strength]
kind = "none"
)").substr(1);
  expect_error({{"deck.toml", charge_including("hx.toml")}, {"hx.toml", material}},
               {"hx.toml", 12, 15, "explosive.cj_pressure", "must be below density * detonation_velocity^2"});
}

TEST(DeckExplosive, ShippedCompBMaterials) {
  ParseOptions options;
  options.include_dirs = {HVI_SOURCE_DIR "/decks"};
  const auto material = [&](const std::string& file) {
    const std::string deck = charge_including("materials/" + file);
    const FileReader files = local_file_reader();
    const FileReader read = [&](const std::string& path) {
      return path == "deck.toml" ? std::optional<std::string>(deck) : files(path);
    };
    return parse_deck("deck.toml", read, options).materials.at(0);
  };
  const Material elek = material("comp_b_elek.toml");
  EXPECT_DOUBLE_EQ(elek.density, 1730);
  EXPECT_DOUBLE_EQ(elek.eos.jwl_A, 497e9);
  EXPECT_DOUBLE_EQ(elek.eos.E0, 9.35e9);
  EXPECT_DOUBLE_EQ(elek.explosive.detonation_velocity, 8250);
  EXPECT_DOUBLE_EQ(elek.explosive.cj_pressure, 29.2e9);
  const Material dobratz = material("comp_b_dobratz.toml");
  EXPECT_DOUBLE_EQ(dobratz.density, 1717);
  EXPECT_DOUBLE_EQ(dobratz.eos.jwl_B, 7.67e9);
  EXPECT_DOUBLE_EQ(dobratz.eos.R2, 1.10);
  EXPECT_DOUBLE_EQ(dobratz.explosive.detonation_velocity, 7980);
  EXPECT_DOUBLE_EQ(dobratz.explosive.cj_pressure, 29.5e9);
}

TEST(DeckExplosive, DetonationColumnDeckParses) {
  const std::string path = HVI_SOURCE_DIR "/decks/detonation_column.toml";
  ParseOptions options;
  options.include_dirs = default_include_dirs();
  const Model model = parse_deck(path, local_file_reader(), options);
  ASSERT_EQ(model.materials.size(), 1u);
  EXPECT_TRUE(model.materials[0].explosive.present);
  ASSERT_EQ(model.detonations.size(), 1u);
  EXPECT_EQ(model.detonations[0].body, 0);
  EXPECT_NE(std::find(model.output.fields.begin(), model.output.fields.end(), "pressure"), model.output.fields.end());
  // The run lasts until the front, from the centre of one end, reaches the other end, 80 mm away.
  EXPECT_NEAR(model.run.end_time, 80e-3 / model.materials[0].explosive.detonation_velocity, 0.05e-6);
}

}  // namespace
}  // namespace hvi::deck
