// A restart refuses a deck that changes the physics of the checkpointed model, at the changed key,
// and accepts one that changes only the run control, the layout or the deck's folder.
#include <gtest/gtest.h>

#include "deck_test_support.hpp"
#include "hvi/deck/restart_changes.hpp"

namespace hvi::deck {
namespace {

const char* const kDeck = R"([run]
end_time = 1e-5

[[material]]
name = "steel"
include = "steel.toml"

[[body]]
name = "bar"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, 0], max = [0.01, 0.01, 0.01] }
)";

const char* const kSteel = R"(density = 7850
elastic = { youngs_modulus = 210e9, poisson_ratio = 0.3 }
eos = { kind = "linear" }
strength = { kind = "elastic" }
)";

Model parse(const std::string& deck, const std::string& steel = kSteel, const std::string& path = "deck.toml") {
  const std::string folder = path.find('/') == std::string::npos ? "" : path.substr(0, path.rfind('/') + 1);
  return parse_deck(path, memory_reader({{path, deck}, {folder + "steel.toml", steel}}));
}

std::string replaced(std::string text, const std::string& from, const std::string& to) {
  const auto at = text.find(from);
  EXPECT_NE(at, std::string::npos) << from;
  return text.replace(at, from.size(), to);
}

TEST(RestartChanges, SameDeckOrOnlyRunControlChangedIsAccepted) {
  const Model stored = parse(kDeck);
  EXPECT_NO_THROW(refuse_physics_changes(stored, parse(kDeck), "c.h5"));
  const std::string run_control = replaced(kDeck, "end_time = 1e-5", "end_time = 2e-5\n[output]\ninterval = 1e-6");
  EXPECT_NO_THROW(refuse_physics_changes(stored, parse(run_control), "c.h5"));
}

TEST(RestartChanges, LayoutCommentsNumberFormsAndFolderDoNotCount) {
  const Model stored = parse(kDeck);
  // The same values written another way: a comment, 1e-3 as 0.001, 7850 as 7850.0, the inline table
  // as a [table] header, and the deck read from another folder.
  std::string deck = replaced(kDeck, "spacing = 1e-3", "# finer later\nspacing = 0.001");
  std::string steel = replaced(kSteel, "density = 7850", "density = 7850.0");
  steel = replaced(steel, "eos = { kind = \"linear\" }\n", "") + "[eos]\nkind = \"linear\"\n";
  EXPECT_NO_THROW(refuse_physics_changes(stored, parse(deck, steel, "moved/deck.toml"), "c.h5"));
}

TEST(RestartChanges, ChangedDeckKeyIsRefusedAtItsLine) {
  const Model stored = parse(kDeck);
  const Model now = parse(replaced(kDeck, "spacing = 1e-3", "spacing = 5e-4"));
  expect_input_error([&] { refuse_physics_changes(stored, now, "c.h5"); },
                     {"deck.toml", 11, 11, "body.spacing",
                      "a restart cannot change the physics: 1e-3 in the deck stored in c.h5, 5e-4 now ([[body]] 'bar')"});
}

TEST(RestartChanges, ChangeInsideAnInlineTableNamesTheNestedKey) {
  const Model stored = parse(kDeck);
  const Model now = parse(replaced(kDeck, "max = [0.01, 0.01, 0.01]", "max = [0.01, 0.01, 0.02]"));
  expect_input_error([&] { refuse_physics_changes(stored, now, "c.h5"); },
                     {"deck.toml", 12, 61, "body.shape.max[2]", "0.01 in the deck stored in c.h5, 0.02 now"});
}

TEST(RestartChanges, ChangedIncludeFileIsRefusedInThatFile) {
  const Model stored = parse(kDeck);
  const Model now = parse(kDeck, replaced(kSteel, "poisson_ratio = 0.3", "poisson_ratio = 0.29"));
  expect_input_error([&] { refuse_physics_changes(stored, now, "c.h5"); },
                     {"steel.toml", 2, 53, "elastic.poisson_ratio",
                      "0.3 in the deck stored in c.h5 (steel.toml), 0.29 now"});
}

TEST(RestartChanges, RemovedKeyPointsAtItsTable) {
  const Model stored = parse(replaced(kDeck, "spacing = 1e-3", "spacing = 1e-3\nvelocity = [0, 0, -10]"));
  const Model now = parse(kDeck);
  expect_input_error([&] { refuse_physics_changes(stored, now, "c.h5"); },
                     {"deck.toml", 8, 1, "body.velocity", "[0, 0, -10] in the deck stored in c.h5, absent now"});
}

}  // namespace
}  // namespace hvi::deck
