// [[contact]] (docs/deck.md): the default pairs (penalty for every pair with an FE body and for two
// SPH solids, kernel when one SPH body is a fluid or an explosive), entries that change a pair's
// settings or kind, self-contact of an FE body (named alone, off by default), and errors that name
// line, column and key.
#include <gtest/gtest.h>

#include <string>

#include "deck_test_support.hpp"
#include "hvi/core/error.hpp"
#include "hvi/deck/parser.hpp"

namespace hvi::deck {
namespace {

// An SPH sphere (body 0), an FE plate (1), an FE backing plate (2) and an SPH witness (3); the
// contact entries start at line 34.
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
[[body]]
name = "plate"
material = "steel"
method = "fem"
spacing = 2e-3
shape = { kind = "box", min = [-0.01, -0.01, -0.012], max = [0.01, 0.01, -0.006] }
[[body]]
name = "backing"
material = "steel"
method = "fem"
spacing = 2e-3
shape = { kind = "box", min = [-0.01, -0.01, -0.018], max = [0.01, 0.01, -0.012] }
[[body]]
name = "witness"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0.02, 0, 0], max = [0.03, 0.01, 0.01] }

)";

Model parse(const std::string& contacts) {
  return parse_deck("deck.toml", memory_reader({{"deck.toml", kBodies + contacts}}), ParseOptions{});
}

void expect_error(const std::string& contacts, int line, int column, const std::string& key,
                  const std::string& message) {
  expect_input_error([&] { parse(contacts); }, {"", line, column, key, message});
}

TEST(DeckContact, EveryPairOfSolidsIsInPenaltyContactByDefault) {
  const Model model = parse("");
  // (sphere, witness) are both SPH solids: particle penalty contact; the rest segment contact.
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 3}};
  ASSERT_EQ(model.contacts.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(model.contacts[k].first, expected[k].first);
    EXPECT_EQ(model.contacts[k].second, expected[k].second);
    EXPECT_EQ(model.contacts[k].kind, ContactKind::Penalty);
    EXPECT_EQ(model.contacts[k].particles_only, k == 2);
    EXPECT_DOUBLE_EQ(model.contacts[k].penalty_scale, 1.0);
    EXPECT_DOUBLE_EQ(model.contacts[k].damping, 0.0);
    EXPECT_DOUBLE_EQ(model.contacts[k].friction, 0.0);
  }
}

TEST(DeckContact, EntriesChangeOrSwitchOffTheirPairOnly) {
  const Model model = parse(
      "[[contact]]\nbodies = [\"plate\", \"sphere\"]\npenalty_scale = 0.1\ndamping = 0.2\nfriction = 0.15\n"
      "[[contact]]\nbodies = [\"backing\", \"plate\"]\nkind = \"none\"\n");
  EXPECT_EQ(model.contacts[0].first, 0);  // named in either order
  EXPECT_DOUBLE_EQ(model.contacts[0].penalty_scale, 0.1);
  EXPECT_DOUBLE_EQ(model.contacts[0].damping, 0.2);
  EXPECT_DOUBLE_EQ(model.contacts[0].friction, 0.15);
  EXPECT_EQ(model.contacts[0].where.line, 34);
  EXPECT_EQ(model.contacts[1].kind, ContactKind::Penalty);
  EXPECT_DOUBLE_EQ(model.contacts[1].penalty_scale, 1.0);
  EXPECT_DOUBLE_EQ(model.contacts[1].friction, 0.0);
  EXPECT_EQ(model.contacts[3].kind, ContactKind::None);  // (plate, backing)
}

TEST(DeckContact, SphPairsTakePenaltyKernelOrNone) {
  const Model model = parse(
      "[[contact]]\nbodies = [\"sphere\", \"witness\"]\ncontact_distance = 1.2\ndistance_basis = \"smoothing_length\"\n"
      "penalty_scale = 3\n");
  const ContactPair& pair = model.contacts[2];
  EXPECT_TRUE(pair.particle_penalty());
  EXPECT_DOUBLE_EQ(pair.contact_distance, 1.2);
  EXPECT_EQ(pair.distance_basis, DistanceBasis::SmoothingLength);
  EXPECT_DOUBLE_EQ(pair.penalty_scale, 3.0);
  EXPECT_EQ(parse("[[contact]]\nbodies = [\"sphere\", \"witness\"]\nkind = \"kernel\"\n").contacts[2].kind,
            ContactKind::Kernel);
  EXPECT_EQ(parse("[[contact]]\nbodies = [\"sphere\", \"witness\"]\nkind = \"none\"\n").contacts[2].kind,
            ContactKind::None);
}

// A pair with a fluid or an explosive SPH body keeps the kernel interaction by default (products
// must push a ring); a tied pair ties an SPH body to an FE body.
TEST(DeckContact, FluidPairsDefaultToKernelAndTiesJoinSphToFe) {
  const std::string gas =
      "[[material]]\nname = \"gas\"\ndensity = 1\neos = { kind = \"ideal_gas\", gamma = 1.4 }\n"
      "strength = { kind = \"none\" }\n[[body]]\nname = \"cloud\"\nmaterial = \"gas\"\nspacing = 1e-3\n"
      "shape = { kind = \"box\", min = [0.04, 0, 0], max = [0.05, 0.01, 0.01] }\n";
  const Model model = parse(gas + "[[contact]]\nbodies = [\"sphere\", \"plate\"]\nkind = \"tied\"\ntolerance = 5e-4\n");
  const auto find = [&](int a, int b) {
    for (const ContactPair& p : model.contacts)
      if (p.first == a && p.second == b) return p;
    ADD_FAILURE() << "no pair " << a << ", " << b;
    return ContactPair{};
  };
  EXPECT_EQ(find(0, 4).kind, ContactKind::Kernel);
  EXPECT_EQ(find(3, 4).kind, ContactKind::Kernel);
  EXPECT_EQ(find(0, 3).kind, ContactKind::Penalty);
  EXPECT_EQ(find(0, 1).kind, ContactKind::Tied);
  EXPECT_DOUBLE_EQ(*find(0, 1).tie_tolerance, 5e-4);
}

// A body named alone gets its self-contact, with the entry's settings, sorted in among the pairs
// (before its pairs with later bodies); no body has one by default (the test above).
TEST(DeckContact, OneFeBodyNamedAloneIsInContactWithItself) {
  const Model model = parse("[[contact]]\nbodies = [\"backing\"]\npenalty_scale = 0.5\nfriction = 0.1\n");
  const std::vector<std::pair<int, int>> expected = {{0, 1}, {0, 2}, {0, 3}, {1, 2}, {1, 3}, {2, 2}, {2, 3}};
  ASSERT_EQ(model.contacts.size(), expected.size());
  for (std::size_t k = 0; k < expected.size(); ++k) {
    EXPECT_EQ(model.contacts[k].first, expected[k].first);
    EXPECT_EQ(model.contacts[k].second, expected[k].second);
    EXPECT_EQ(model.contacts[k].kind, ContactKind::Penalty);
  }
  EXPECT_DOUBLE_EQ(model.contacts[5].penalty_scale, 0.5);
  EXPECT_DOUBLE_EQ(model.contacts[5].friction, 0.1);
  EXPECT_DOUBLE_EQ(model.contacts[3].penalty_scale, 1.0);
}

TEST(DeckContact, ErrorsNameLineColumnAndKey) {
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\nkind = \"kernel\"\n", 36, 8, "contact.kind",
               "not both SPH bodies");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"witness\"]\nkind = \"tied\"\n", 36, 8, "contact.kind",
               "not one of each");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\ncontact_distance = 1.0\n", 36, 20,
               "contact.contact_distance", "two SPH bodies only");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"witness\"]\ncontact_distance = 3.0\n", 36, 20,
               "contact.contact_distance", "");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\ntolerance = 1e-3\n", 36, 13, "contact.tolerance",
               "tied pair");
  expect_error("[[contact]]\nbodies = [\"sphere\"]\n", 35, 10, "contact.bodies", "self-contact needs the segments");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\", \"backing\"]\n", 35, 10, "contact.bodies",
               "two different");
  expect_error("[[contact]]\nbodies = [\"plate\"]\n[[contact]]\nbodies = [\"plate\"]\n", 37, 10, "contact.bodies",
               "already sets this pair");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plat\"]\n", 35, 21, "contact.bodies", "plate");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\npenalty_scale = 5\n", 36, 17,
               "contact.penalty_scale", "");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\ndamping = -0.1\n", 36, 11, "contact.damping", "");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\nkind = \"glued\"\n", 36, 8, "contact.kind", "tied");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\n[[contact]]\nbodies = [\"plate\", \"sphere\"]\n", 37,
               10, "contact.bodies", "already sets this pair");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\nfriction = -0.1\n", 36, 12, "contact.friction", "");
  expect_error("[[contact]]\nbodies = [\"sphere\", \"plate\"]\nstatic_friction = 0.1\n", 36, 1,
               "contact.static_friction", "unknown");
}

}  // namespace
}  // namespace hvi::deck
