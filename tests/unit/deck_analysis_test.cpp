// [fragments] and [metrics] (docs/deck.md extension): defaults, resolution of body names, and errors
// that name line, column and key.
#include <gtest/gtest.h>

#include <string>

#include "hvi/core/error.hpp"
#include "deck_test_support.hpp"
#include "hvi/deck/parser.hpp"

namespace hvi::deck {
namespace {

// Two steel bodies (lines 11-21) and a Comp B charge (lines 23-33); the analysis sections start
// at line 35.
const std::string kBodies = R"([run]
end_time = 1e-5

[[material]]
name = "steel"
density = 7800
elastic = { shear_modulus = 79e9 }
eos = { kind = "linear", bulk_modulus = 160e9 }
strength = { kind = "elastic" }

[[body]]
name = "sphere"
material = "steel"
spacing = 1e-3
shape = { kind = "sphere", radius = 0.005 }
velocity = [0, 0, -800]

[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-0.01, -0.01, -0.012], max = [0.01, 0.01, -0.006] }

[[material]]
name = "compb"
include = "materials/comp_b_dobratz.toml"

[[body]]
name = "charge"
material = "compb"
spacing = 1e-3
shape = { kind = "box", min = [0.02, 0, 0], max = [0.03, 0.01, 0.01] }


)";

Model parse(const std::string& analysis) {
  ParseOptions options;
  options.include_dirs = default_include_dirs();
  return parse_deck("deck.toml", memory_then_disk_reader({{"deck.toml", kBodies + analysis}}), options);
}

void expect_error(const std::string& analysis, int line, int column, const std::string& key,
                  const std::string& message) {
  expect_input_error([&] { parse(analysis); }, {"", line, column, key, message});
}

TEST(DeckAnalysis, FragmentDefaultsLeaveTheExplosiveOut) {
  const Model model = parse("[fragments]\n");
  ASSERT_TRUE(model.fragments.has_value());
  EXPECT_EQ(model.fragments->method, FragmentMethod::Connectivity);
  EXPECT_FALSE(model.fragments->eps.has_value());
  EXPECT_EQ(model.fragments->dust, 2);
  EXPECT_TRUE(model.fragments->skip_failed);
  EXPECT_EQ(model.fragments->bodies, (std::vector<int>{0, 1}));
  EXPECT_FALSE(parse("").fragments.has_value());
}

TEST(DeckAnalysis, FragmentSettings) {
  const Model model =
      parse("[fragments]\nmethod = \"dbscan\"\neps = 2e-3\nmin_points = 5\ndust = 0\nskip_failed = false\n"
            "bodies = [\"plate\", \"charge\"]\n");
  EXPECT_EQ(model.fragments->method, FragmentMethod::Dbscan);
  EXPECT_DOUBLE_EQ(*model.fragments->eps, 2e-3);
  EXPECT_EQ(model.fragments->min_points, 5);
  EXPECT_EQ(model.fragments->dust, 0);
  EXPECT_FALSE(model.fragments->skip_failed);
  EXPECT_EQ(model.fragments->bodies, (std::vector<int>{1, 2}));
}

TEST(DeckAnalysis, FragmentErrors) {
  expect_error("[fragments]\nmethod = \"kmeans\"\n", 36, 10, "fragments.method", "kmeans");
  expect_error("[fragments]\neps = -1\n", 36, 7, "fragments.eps", "must be > 0");
  expect_error("[fragments]\nmin_points = 3\n", 36, 14, "fragments.min_points", "only applies to method = \"dbscan\"");
  expect_error("[fragments]\nbodies = [\"plat\"]\n", 36, 11, "fragments.bodies", "plat");
  expect_error("[fragments]\nmethd = \"dbscan\"\n", 36, 1, "fragments.methd", "did you mean 'method'?");
}

TEST(DeckAnalysis, MetricsDirectionFromTheImpactor) {
  const Model model = parse("[metrics]\nimpactor = \"sphere\"\ntarget = \"plate\"\n");
  EXPECT_EQ(model.metrics.impactor, 0);
  EXPECT_EQ(model.metrics.target, 1);
  ASSERT_TRUE(model.metrics.direction.has_value());
  EXPECT_EQ(*model.metrics.direction, (Vec3{0, 0, -1}));
  const Model given = parse("[metrics]\nimpactor = \"sphere\"\ndirection = [0, 3, 4]\n");
  EXPECT_NEAR((*given.metrics.direction)[1], 0.6, 1e-15);
  EXPECT_EQ(parse("").metrics.impactor, -1);
}

TEST(DeckAnalysis, MetricsErrors) {
  expect_error("[metrics]\nimpactor = \"spere\"\n", 36, 12, "metrics.impactor", "did you mean 'sphere'?");
  expect_error("[metrics]\nimpactor = \"plate\"\n", 35, 1, "metrics.direction", "has no initial velocity");
  expect_error("[metrics]\nimpactor = \"sphere\"\ntarget = \"sphere\"\n", 37, 10, "metrics.target",
               "another body");
  expect_error("[metrics]\ntarget = \"plate\"\n", 35, 1, "metrics.direction", "needs the impact direction");
}

}  // namespace
}  // namespace hvi::deck
