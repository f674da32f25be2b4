// --set PATH=VALUE (docs/deck.md "Changing a deck from the command line"): a key replaced or added
// before validation, an array-of-tables entry picked by name or index, the overrides kept as the
// model's last source, and a clear error for each malformed override or bad value.
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "deck_test_support.hpp"
#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"

namespace hvi::deck {
namespace {

const std::string kOverrideDeck = R"(title = "two blocks"
[run]
end_time = 1e-5

[[material]]
name = "steel"
density = 7800
elastic = { shear_modulus = 79e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "elastic" }

[[body]]
name = "projectile"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0.001], max = [0.004, 0.004, 0.005] }
velocity = [0, 0, -500]

[[body]]
name = "target"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-0.01, -0.01, -0.004], max = [0.01, 0.01, 0] }
)";

Model parse_with(const std::vector<std::string>& overrides) {
  ParseOptions options;
  options.overrides = overrides;
  return parse_deck("deck.toml", memory_reader({{"deck.toml", kOverrideDeck}}), options);
}

TEST(DeckOverrides, ReplaceAddAndPickEntriesByNameOrIndex) {
  const Model model = parse_with({"run.end_time=2e-5", "body.projectile.velocity=[0, 0, -700]",
                                  "body.1.spacing=0.5e-3", "material.steel.density=7850", "title=\"set\"",
                                  "output.interval=1e-6"});
  EXPECT_EQ(model.run.end_time, 2e-5);
  EXPECT_EQ(model.bodies[0].velocity[2], -700.0);
  EXPECT_EQ(model.bodies[1].spacing, 0.5e-3);
  EXPECT_EQ(model.bodies[0].spacing, 1e-3);
  EXPECT_EQ(model.materials[0].density, 7850.0);
  EXPECT_EQ(model.title, "set");
  EXPECT_EQ(model.output.interval, 1e-6);  // [output] was not in the deck: created
  // The last override of a key wins, as a deck read top to bottom would have it.
  EXPECT_EQ(parse_with({"run.end_time=2e-5", "run.end_time=3e-5"}).run.end_time, 3e-5);
}

TEST(DeckOverrides, KeptAsTheModelsLastSource) {
  const Model plain = parse_with({});
  ASSERT_EQ(plain.sources.size(), 1u);
  const Model set = parse_with({"run.end_time=2e-5", "body.target.spacing=2e-3"});
  ASSERT_EQ(set.sources.size(), 2u);
  EXPECT_EQ(set.sources.back().first, kOverridesSource);
  EXPECT_EQ(set.sources.back().second, "run.end_time=2e-5\nbody.target.spacing=2e-3\n");
  // The digest a restart compares covers them.
  EXPECT_NE(source_digest(plain), source_digest(set));
}

TEST(DeckOverrides, MalformedOverridesNameTheOptionAndPath) {
  const auto expect = [](const std::string& assignment, const std::string& file, const std::string& key,
                         const std::string& message) {
    expect_input_error([&] { parse_with({assignment}); }, {file, 0, 0, key, message});
  };
  expect("end_time", "command line", "--set", "expected PATH=VALUE, got 'end_time'");
  expect("=3", "command line", "--set", "expected PATH=VALUE");
  expect("run..end_time=1", "--set run..end_time", "run..end_time", "a key in the path is empty");
  expect("run.end_time=abc", "--set run.end_time", "run.end_time", "the value is not TOML");
  expect("run.end_time=", "--set run.end_time", "run.end_time", "the value is not TOML");
  expect("body.projectil.velocity=[0, 0, 1]", "--set body.projectil.velocity", "body.projectil.velocity",
         "the deck has no [[body]] named 'projectil' (it has: projectile, target) and no entry of that index (0-1)");
  expect("body.5.velocity=[0, 0, 1]", "--set body.5.velocity", "body.5.velocity", "no [[body]] named '5'");
  expect("body.velocity=[0, 0, 1]", "--set body.velocity", "body.velocity",
         "[[body]] has several entries: name one and its key, e.g. body.NAME.velocity");
  expect("body=1", "--set body", "body", "[[body]] is a list of entries");
  expect("run.end_time.unit=1", "--set run.end_time.unit", "run.end_time.unit", "'run.end_time' is a value, not a table");
}

TEST(DeckOverrides, TheValuesAreValidatedAsTheDecksAtSet) {
  // What the deck's validation finds in an overridden key is reported at "--set" (its value has no
  // line), with the key.
  expect_input_error([] { parse_with({"run.end_time=-1"}); }, {"--set", 0, 0, "run.end_time", "must be > 0"});
  expect_input_error([] { parse_with({"run.end_tme=1"}); },
                     {"--set", 0, 0, "run.end_tme", "did you mean 'end_time'?"});
  expect_input_error([] { parse_with({"body.target.velocity=\"fast\""}); },
                     {"--set", 0, 0, "body.velocity", "expected an array"});
  expect_input_error([] { parse_with({"body.target.spacing=-1"}); }, {"--set", 0, 0, "body.spacing", "must be > 0"});
}

}  // namespace
}  // namespace hvi::deck
