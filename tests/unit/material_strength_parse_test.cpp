// [strength] kinds johnson_cook, cowper_symonds and rusinek_klepaczko (docs/deck.md, thesis 4.1.1): the
// values and defaults they give, and every key's rule with the exact file:line:col, key path and
// message of the error, read through parse_material_file (and once through a deck's include).
#include <gtest/gtest.h>

#include <cmath>
#include <map>

#include "hvi/deck/parser.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

// A material file whose [strength] table is `strength` (its lines start at line 8; line 7 is the
// [strength] header).
std::string material_file(const std::string& strength, bool elastic = true) {
  return std::string("name = \"steel\"\n") + "density = 7800\n" +
         (elastic ? "elastic = { youngs_modulus = 212e9, poisson_ratio = 0.29 }\n" : "# no elastic table\n") +
         "eos = { kind = \"mie_gruneisen\", c0 = 4570, s1 = 1.4, gamma0 = 1.67 }\n" + "# line 5\n" + "# line 6\n" +
         "[strength]\n" + strength;
}

const char* const kJohnsonCook = R"(kind = "johnson_cook"
A = 880e6
B = 833e6
n = 0.26
C = 0.025
m = 0.75
T_melt = 1600
)";

const char* const kCowperSymonds = R"(kind = "cowper_symonds"
A = 880e6
B = 830e6
n = 0.26
m = 0.75
C = 9e6
p = 5
T_melt = 1600
)";

const char* const kRusinekKlepaczko = R"(kind = "rusinek_klepaczko"
B0 = 1600e6
n0 = 0.12
eps0 = 1.8e-2
nu = 0.225
sigma0_star = 352e6
m = 1.10
D2 = 0.0108
theta_star = 0.59
T_melt = 1600
)";

// `table` with line `line` (1-based within the table) replaced by `text` ("" deletes it).
std::string with_line(const char* table, int line, const std::string& text) {
  std::string out, rest = table;
  for (int n = 1; !rest.empty(); ++n) {
    const std::size_t end = rest.find('\n');
    const std::string current = rest.substr(0, end);
    rest = end == std::string::npos ? "" : rest.substr(end + 1);
    if (n != line)
      out += current + "\n";
    else if (!text.empty())
      out += text + "\n";
  }
  return out;
}

Material parse(const std::string& strength, bool elastic = true) {
  return parse_material_file("steel.toml", memory_reader({{"steel.toml", material_file(strength, elastic)}}));
}

struct Expected {
  int line;
  int column;
  std::string key;
  std::string message;  // a part of the message
};

void expect_error(const std::string& strength, const Expected& expected, bool elastic = true) {
  expect_input_error([&] { parse(strength, elastic); },
                     {"steel.toml", expected.line, expected.column, expected.key, expected.message});
}

TEST(MaterialStrengthParse, JohnsonCookValuesAndDefaults) {
  const StrengthParams p = parse(kJohnsonCook).strength;
  EXPECT_EQ(p.kind, StrengthKind::JohnsonCook);
  EXPECT_EQ(p.A, 880e6);
  EXPECT_EQ(p.B, 833e6);
  EXPECT_EQ(p.n, 0.26);
  EXPECT_EQ(p.C, 0.025);
  EXPECT_EQ(p.m, 0.75);
  EXPECT_EQ(p.T_melt, 1600.0);
  EXPECT_EQ(p.T_room, 293.0);          // default
  EXPECT_EQ(p.strain_rate_ref, 1.0);   // default
  EXPECT_EQ(p.where.line, 7);
  const StrengthParams q =
      parse(std::string(kJohnsonCook) + "T_room = 300\nstrain_rate_ref = 1e-3\n").strength;
  EXPECT_EQ(q.T_room, 300.0);
  EXPECT_EQ(q.strain_rate_ref, 1e-3);
}

TEST(MaterialStrengthParse, CowperSymondsValues) {
  const StrengthParams p = parse(kCowperSymonds).strength;
  EXPECT_EQ(p.kind, StrengthKind::CowperSymonds);
  EXPECT_EQ(p.B, 830e6);
  EXPECT_EQ(p.C, 9e6);
  EXPECT_EQ(p.p, 5.0);
  EXPECT_EQ(p.T_room, 293.0);
}

TEST(MaterialStrengthParse, RusinekKlepaczkoValuesAndDerivedD1) {
  const StrengthParams p = parse(kRusinekKlepaczko).strength;
  EXPECT_EQ(p.kind, StrengthKind::RusinekKlepaczko);
  EXPECT_EQ(p.rk_B0, 1600e6);
  EXPECT_EQ(p.rk_n0, 0.12);
  EXPECT_EQ(p.rk_eps0, 1.8e-2);
  EXPECT_EQ(p.rk_nu, 0.225);
  EXPECT_EQ(p.rk_sigma0_star, 352e6);
  EXPECT_EQ(p.rk_m, 1.10);
  EXPECT_EQ(p.rk_D2, 0.0108);
  EXPECT_EQ(p.rk_theta_star, 0.59);
  EXPECT_EQ(p.rk_rate_max, 1e7);   // defaults: Table 6.1
  EXPECT_EQ(p.rk_rate_min, 1e-5);
  // D1 from 4.1.11: D1 (T_room / T_melt) ln(rate_max / rate_min) = 1 -> 1600 / (293 ln 1e12) = 0.19763.
  EXPECT_NEAR(p.rk_D1, 0.19763, 1e-5);
  EXPECT_NEAR(p.rk_D1 * 293.0 / 1600.0 * std::log(1e12), 1.0, 1e-14);
  // Given, it is taken as it is (Table 6.1: 0.49); the rate window moves the derived value.
  EXPECT_EQ(parse(std::string(kRusinekKlepaczko) + "D1 = 0.49\n").strength.rk_D1, 0.49);
  const StrengthParams window =
      parse(std::string(kRusinekKlepaczko) + "strain_rate_max = 1e6\nstrain_rate_min = 1e-4\n").strength;
  EXPECT_EQ(window.rk_rate_max, 1e6);
  EXPECT_EQ(window.rk_rate_min, 1e-4);
  EXPECT_NEAR(window.rk_D1, 1600.0 / (293.0 * std::log(1e10)), 1e-12);
}

TEST(MaterialStrengthParse, ThroughADeckInclude) {
  const Files files = {{"deck.toml", "[run]\nend_time = 1e-5\n[[material]]\nname = \"s\"\ninclude = \"steel.toml\"\n"},
                       {"steel.toml", material_file(kCowperSymonds)}};
  const Model model = parse_deck("deck.toml", memory_reader(files));
  EXPECT_EQ(model.materials.at(0).strength.kind, StrengthKind::CowperSymonds);
  EXPECT_EQ(model.materials.at(0).strength.p, 5.0);
}

TEST(MaterialStrengthParse, EveryKindNeedsAnElasticTable) {
  for (const char* table : {kJohnsonCook, kCowperSymonds, kRusinekKlepaczko})
    expect_error(table, {7, 1, "strength.kind", "needs an [elastic] table (only kind 'none' does without)"}, false);
}

TEST(MaterialStrengthParse, UnknownKeysGetAHint) {
  expect_error(with_line(kJohnsonCook, 7, "T_mlt = 1600"),
               {14, 1, "strength.T_mlt", "unknown key 'T_mlt' in 'strength' of material file 'steel.toml'; "
                                         "did you mean 'T_melt'?"});
  // A key of another kind is unknown here: Cowper-Symonds has no reference rate.
  expect_error(std::string(kCowperSymonds) + "strain_rate_ref = 1\n",
               {16, 1, "strength.strain_rate_ref", "unknown key 'strain_rate_ref' in 'strength'"});
  expect_error(std::string(kRusinekKlepaczko) + "sigma0 = 352e6\n",
               {18, 1, "strength.sigma0", "did you mean 'sigma0_star'?"});
  // Without a kind, a misspelt kind is still recognised.
  expect_error(with_line(kJohnsonCook, 1, "knd = \"johnson_cook\""), {8, 1, "strength.knd", "did you mean 'kind'?"});
}

TEST(MaterialStrengthParse, MissingRequiredKeysNameTheTable) {
  expect_error(with_line(kJohnsonCook, 5, ""),
               {7, 1, "strength.C", "missing required key 'C' in 'strength' of material file 'steel.toml'"});
  expect_error(with_line(kJohnsonCook, 7, ""), {7, 1, "strength.T_melt", "missing required key 'T_melt'"});
  expect_error(with_line(kCowperSymonds, 7, ""), {7, 1, "strength.p", "missing required key 'p'"});
  expect_error(with_line(kRusinekKlepaczko, 9, ""), {7, 1, "strength.theta_star", "missing required key 'theta_star'"});
}

TEST(MaterialStrengthParse, RangesOfJohnsonCookAndCowperSymonds) {
  expect_error(with_line(kJohnsonCook, 2, "A = -1e6"), {9, 5, "strength.A", "must be >= 0, got -1e+06"});
  expect_error(with_line(kJohnsonCook, 4, "n = -0.1"), {11, 5, "strength.n", "must be >= 0, got -0.1"});
  expect_error(with_line(kJohnsonCook, 5, "C = -0.01"), {12, 5, "strength.C", "must be >= 0, got -0.01"});
  expect_error(with_line(kJohnsonCook, 6, "m = 0"), {13, 5, "strength.m", "must be > 0, got 0"});
  expect_error(std::string(kJohnsonCook) + "strain_rate_ref = 0\n",
               {15, 19, "strength.strain_rate_ref", "must be > 0, got 0"});
  expect_error(with_line(kCowperSymonds, 6, "C = 0"), {13, 5, "strength.C", "must be > 0, got 0"});
  expect_error(with_line(kCowperSymonds, 7, "p = -5"), {14, 5, "strength.p", "must be > 0, got -5"});
}

TEST(MaterialStrengthParse, MeltMustBeAboveRoomTemperature) {
  expect_error(with_line(kJohnsonCook, 7, "T_melt = 250"),
               {14, 10, "strength.T_melt", "must be above T_room (293 K), got 250"});
  expect_error(std::string(with_line(kCowperSymonds, 8, "T_melt = 350")) + "T_room = 400\n",
               {15, 10, "strength.T_melt", "must be above T_room (400 K), got 350"});
  expect_error(std::string(kRusinekKlepaczko) + "T_room = 1600\n",
               {17, 10, "strength.T_melt", "must be above T_room (1600 K), got 1600"});
  expect_error(std::string(kJohnsonCook) + "T_room = 0\n", {15, 10, "strength.T_room", "must be > 0, got 0"});
}

TEST(MaterialStrengthParse, RangesOfRusinekKlepaczko) {
  expect_error(with_line(kRusinekKlepaczko, 2, "B0 = 0"), {9, 6, "strength.B0", "must be > 0, got 0"});
  expect_error(with_line(kRusinekKlepaczko, 3, "n0 = -0.12"), {10, 6, "strength.n0", "must be >= 0, got -0.12"});
  expect_error(with_line(kRusinekKlepaczko, 4, "eps0 = 0"), {11, 8, "strength.eps0", "must be > 0, got 0"});
  expect_error(with_line(kRusinekKlepaczko, 5, "nu = -0.2"), {12, 6, "strength.nu", "must be >= 0, got -0.2"});
  expect_error(with_line(kRusinekKlepaczko, 6, "sigma0_star = -1"),
               {13, 15, "strength.sigma0_star", "must be >= 0, got -1"});
  expect_error(with_line(kRusinekKlepaczko, 8, "D2 = -0.01"), {15, 6, "strength.D2", "must be >= 0, got -0.01"});
  expect_error(with_line(kRusinekKlepaczko, 9, "theta_star = 0"),
               {16, 14, "strength.theta_star", "must be > 0, got 0"});
  expect_error(std::string(kRusinekKlepaczko) + "D1 = 0\n", {18, 6, "strength.D1", "must be > 0, got 0"});
  // The rate window: the bound that was written is blamed.
  expect_error(std::string(kRusinekKlepaczko) + "strain_rate_min = 1e8\n",
               {18, 19, "strength.strain_rate_min", "must be below strain_rate_max (1e+07 1/s), got 1e+08"});
  expect_error(std::string(kRusinekKlepaczko) + "strain_rate_max = 1e-6\n",
               {18, 19, "strength.strain_rate_max", "must be above strain_rate_min (1e-05 1/s), got 1e-06"});
  expect_error(std::string(kRusinekKlepaczko) + "strain_rate_min = 0\n",
               {18, 19, "strength.strain_rate_min", "must be > 0, got 0"});
}

}  // namespace
}  // namespace hvi::deck
