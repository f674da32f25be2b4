// [[body]] shape kind "hybrid_plate" (thesis 4.4.2): one entry expands into an SPH core (a cylinder
// of core_radius through the plate) and the FE plate_with_hole ring around it, tied together; the
// entries that name the plate reach both parts (boundary, initial, contact) or its core (metrics).
#include <gtest/gtest.h>

#include <string>

#include "deck_test_support.hpp"
#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"

namespace hvi::deck {
namespace {

const std::string kDeck = R"([run]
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
shape = { kind = "sphere", radius = 0.005, center = [0, 0, 0.01] }
velocity = [0, 0, -800]
[[body]]
name = "plate"
material = "steel"
spacing = 1e-3
distribution = "cylindrical"
element = "assumed_strain"
shape = { kind = "hybrid_plate", size = [0.1, 0.08], thickness = 0.01, core_radius = 0.015, center = [0, 0, -0.005], bias = 1.2 }
[[boundary]]
body = "plate"
region = { kind = "box", min = [0.045, -1, -1], max = [1, 1, 1] }
fix = ["x", "y", "z"]
[metrics]
impactor = "sphere"
target = "plate"
)";

Model parse(const std::string& more = "") {
  return parse_deck("deck.toml", memory_reader({{"deck.toml", kDeck + more}}), ParseOptions{});
}

TEST(DeckHybridPlate, ExpandsIntoACoreAndARingTiedTogether) {
  const Model model = parse();
  ASSERT_EQ(model.bodies.size(), 3u);
  ASSERT_EQ(model.hybrids.size(), 1u);
  const HybridPlate& hybrid = model.hybrids[0];
  EXPECT_EQ(hybrid.name, "plate");
  const Body& core = model.bodies[hybrid.core];
  const Body& ring = model.bodies[hybrid.ring];
  EXPECT_EQ(core.name, "plate_core");
  EXPECT_EQ(ring.name, "plate_ring");
  EXPECT_EQ(core.method, Method::Sph);
  EXPECT_EQ(core.distribution, Distribution::Cylindrical);
  EXPECT_EQ(core.shape.kind, ShapeKind::Cylinder);
  EXPECT_DOUBLE_EQ(core.shape.radius, 0.015);
  EXPECT_DOUBLE_EQ(core.shape.length, 0.01);
  EXPECT_DOUBLE_EQ(core.shape.base[2], -0.01);
  EXPECT_EQ(ring.method, Method::Fem);
  EXPECT_EQ(ring.shape.kind, ShapeKind::PlateWithHole);
  EXPECT_DOUBLE_EQ(ring.shape.hole_radius, 0.015);
  EXPECT_DOUBLE_EQ(ring.shape.bias, 1.2);
  EXPECT_EQ(*ring.element, ElementKind::AssumedStrain);
  // The core and the ring are tied; the sphere meets the core by particle penalty, the ring by
  // segment penalty.
  for (const ContactPair& pair : model.contacts) {
    if (pair.first == hybrid.core && pair.second == hybrid.ring) {
      EXPECT_EQ(pair.kind, ContactKind::Tied);
    }
    if (pair.first == 0 && pair.second == hybrid.core) {
      EXPECT_TRUE(pair.particle_penalty());
    }
    if (pair.first == 0 && pair.second == hybrid.ring) {
      EXPECT_TRUE(pair.segment_penalty());
    }
  }
  ASSERT_EQ(model.boundaries.size(), 2u) << "the clamp reaches both parts";
  EXPECT_EQ(model.boundaries[0].body, hybrid.core);
  EXPECT_EQ(model.boundaries[1].body, hybrid.ring);
  EXPECT_EQ(model.metrics.target, hybrid.core);
}

TEST(DeckHybridPlate, ContactEntriesReachTheParts) {
  const Model model = parse(
      "[[contact]]\nbodies = [\"sphere\", \"plate\"]\ncontact_distance = 1.2\nfriction = 0.1\n"
      "[[contact]]\nbodies = [\"plate\"]\ntolerance = 5e-4\n");
  for (const ContactPair& pair : model.contacts) {
    if (pair.first == 0 && pair.second == 1) {
      EXPECT_DOUBLE_EQ(pair.contact_distance, 1.2);
      EXPECT_DOUBLE_EQ(pair.friction, 0.1);
    }
    if (pair.first == 0 && pair.second == 2) {
      EXPECT_DOUBLE_EQ(pair.friction, 0.1);
    }
    if (pair.first == 1 && pair.second == 2) {
      EXPECT_DOUBLE_EQ(*pair.tie_tolerance, 5e-4);
    }
  }
}

TEST(DeckHybridPlate, Errors) {
  expect_input_error([] { parse("[[body]]\nname = \"plate_core\"\nmaterial = \"steel\"\nspacing = 1e-3\n"
                                "shape = { kind = \"sphere\", radius = 0.005 }\n"); },
                     {"", 30, 8, "body.name", "already used"});
  const std::string with_method = [] {
    std::string deck = kDeck;
    deck.replace(deck.find("distribution = \"cylindrical\""), 0, "method = \"fem\"\n");
    return deck;
  }();
  expect_input_error([&] { parse_deck("deck.toml", memory_reader({{"deck.toml", with_method}}), ParseOptions{}); },
                     {"", 19, 10, "body.method", "leave method out"});
  expect_input_error([] { parse("[[contact]]\nbodies = [\"sphere\", \"plate\"]\nkind = \"kernel\"\n"); },
                     {"", 31, 8, "contact.kind", "not both SPH bodies"});
}

}  // namespace
}  // namespace hvi::deck
