// Valid decks: the values, defaults and derived quantities parse_deck puts into the Model, include
// resolution, output dir rules, and the shipped material files.
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <map>

#include "hvi/deck/parser.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

const char* const kCompleteDeck = R"(title = "Taylor anvil"

[run]
end_time = 80e-6
cfl = 0.25
max_steps = 1e6
dt_min = 1e-12
progress_interval = 5

[output]
interval = 5e-6
history_interval = 1e-7
fields = ["velocity", "pressure"]

[checkpoint]
interval = 40e-6
keep = 3

[sph]
kernel = "wendland_c2"
formulation = "fluid"
h_factor = 1.5
h_update = "density"
viscosity = { alpha = 0.5 }
h_range = [0.5, 4]

[fem]
hourglass = { kind = "stiffness", coefficient = 0.05 }
bulk_viscosity = { linear = 0.1 }

[[material]]
name = "steel"
density = 7850
elastic = { youngs_modulus = 210e9, poisson_ratio = 0.3 }
eos = { kind = "linear" }
strength = { kind = "linear_hardening", yield_stress = 1e9, tangent_modulus = 2e9 }

[[material]]
name = "copper"
include = "materials/copper.toml"

[[material]]
name = "air"
density = 1.2
eos = { kind = "ideal_gas", gamma = 1.4 }
strength = { kind = "none" }

[[body]]
name = "bar"
material = "copper"
spacing = 0.4e-3
shape = { kind = "cylinder", radius = 3.81e-3, length = 25.4e-3, axis = [0, 0, -2] }
distribution = "cylindrical"
velocity = [0, 0, -190]

[[body]]
name = "anvil"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [-0.02, -0.02, -0.01], max = [0.02, 0.02, 0] }

[[body]]
name = "nose"
material = "steel"
spacing = 1e-3
shape = { kind = "revolved", profile = [[0, 0], [0.01, 0.005], [0.03, 0.005]], base = [0, 0, 0.1] }

[[body]]
name = "ball"
material = "air"
spacing = 1e-3
shape = { kind = "sphere", radius = 0.01 }

[[wall]]
point = [0, 0, -0.01]
normal = [0, 3, 4]

[[boundary]]
body = "anvil"
region = { kind = "box", min = [-1, -1, -1], max = [1, 1, -0.009] }
fix = ["z", "x"]

[[initial]]
body = "ball"
internal_energy = 0.125
)";

const char* const kCopperFile = R"(name = "ofhc"
density = 8960
[elastic]
shear_modulus = 46e9
[eos]
kind = "mie_gruneisen"
c0 = 3940
s1 = 1.489
gamma0 = 2.02
[strength]
kind = "elastic"
[thermal]
specific_heat = 383
)";

Files complete_files() {
  return {{"cases/taylor.toml", kCompleteDeck}, {"cases/materials/copper.toml", kCopperFile}};
}

TEST(DeckParse, CompleteDeckFillsSettings) {
  const Model model = parse_deck("cases/taylor.toml", memory_reader(complete_files()));
  EXPECT_EQ(model.title, "Taylor anvil");
  EXPECT_EQ(model.deck_path, "cases/taylor.toml");
  EXPECT_DOUBLE_EQ(model.run.end_time, 80e-6);
  EXPECT_DOUBLE_EQ(model.effective_cfl(), 0.25);
  EXPECT_EQ(model.run.max_steps, 1000000);  // 1e6 is a float in TOML but an integer here
  EXPECT_DOUBLE_EQ(model.run.dt_min, 1e-12);
  EXPECT_DOUBLE_EQ(model.run.progress_interval, 5.0);
  EXPECT_DOUBLE_EQ(model.run.rebalance_threshold, 1.25);  // default

  EXPECT_DOUBLE_EQ(model.output.interval, 5e-6);
  EXPECT_DOUBLE_EQ(model.output.history_interval, 1e-7);
  EXPECT_EQ(model.output.fields, (std::vector<std::string>{"velocity", "pressure"}));
  EXPECT_EQ(model.checkpoint.interval, 40e-6);
  EXPECT_EQ(model.checkpoint.keep, 3);

  EXPECT_EQ(model.sph.kernel, KernelKind::WendlandC2);
  EXPECT_EQ(model.sph.formulation, Formulation::Fluid);
  EXPECT_DOUBLE_EQ(model.sph.h_factor, 1.5);
  EXPECT_EQ(model.sph.h_update, SmoothingUpdate::Density);
  EXPECT_DOUBLE_EQ(model.sph.viscosity.alpha, 0.5);
  EXPECT_DOUBLE_EQ(model.sph.viscosity.beta, 2.0);  // defaults for the keys left out
  EXPECT_DOUBLE_EQ(model.sph.viscosity.eps, 0.01);
  EXPECT_DOUBLE_EQ(model.sph.skin, 0.3);
  EXPECT_DOUBLE_EQ(model.sph.h_min_ratio, 0.5);
  EXPECT_DOUBLE_EQ(model.sph.h_max_ratio, 4.0);
  EXPECT_TRUE(model.sph.gradient_correction);  // defaults
  EXPECT_FALSE(model.sph.failure_visibility);

  EXPECT_EQ(model.fem.element, ElementKind::OnePoint);
  EXPECT_EQ(model.fem.hourglass, HourglassKind::Stiffness);
  EXPECT_DOUBLE_EQ(model.fem.hourglass_coefficient, 0.05);
  EXPECT_DOUBLE_EQ(model.fem.bulk_linear, 0.1);
  EXPECT_DOUBLE_EQ(model.fem.bulk_quadratic, 1.5);
}

TEST(DeckParse, MaterialsDeriveElasticConstants) {
  const Model model = parse_deck("cases/taylor.toml", memory_reader(complete_files()));
  ASSERT_EQ(model.materials.size(), 3u);

  const Material& steel = model.materials[0];
  EXPECT_EQ(steel.name, "steel");
  EXPECT_DOUBLE_EQ(steel.shear_modulus, 210e9 / (2 * 1.3));  // G = E / (2 (1 + nu))
  EXPECT_EQ(steel.youngs_modulus, 210e9);
  EXPECT_EQ(steel.eos.kind, EosKind::Linear);
  EXPECT_DOUBLE_EQ(steel.eos.bulk_modulus, 210e9 / (3 * (1 - 0.6)));  // K = E / (3 (1 - 2 nu))
  EXPECT_EQ(steel.strength.kind, StrengthKind::LinearHardening);
  EXPECT_DOUBLE_EQ(steel.strength.yield_stress, 1e9);
  EXPECT_DOUBLE_EQ(steel.strength.tangent_modulus, 2e9);
  EXPECT_EQ(steel.file, "cases/taylor.toml");
  EXPECT_EQ(steel.where.line, 31);
  EXPECT_EQ(steel.strength.where.line, 36);

  // The deck's name wins over the file's own; locations point into the file that holds the keys.
  const Material& copper = model.materials[1];
  EXPECT_EQ(copper.name, "copper");
  EXPECT_EQ(copper.file, "cases/materials/copper.toml");
  EXPECT_EQ(copper.where.file, "cases/taylor.toml");
  EXPECT_EQ(copper.where.line, 38);
  EXPECT_DOUBLE_EQ(copper.shear_modulus, 46e9);
  EXPECT_FALSE(copper.youngs_modulus.has_value());
  EXPECT_EQ(copper.eos.kind, EosKind::MieGruneisen);
  EXPECT_DOUBLE_EQ(copper.eos.c0, 3940);
  EXPECT_DOUBLE_EQ(copper.eos.s1, 1.489);
  EXPECT_DOUBLE_EQ(copper.eos.s2, 0.0);
  EXPECT_DOUBLE_EQ(copper.eos.gamma0, 2.02);
  EXPECT_EQ(copper.eos.where.file, "cases/materials/copper.toml");
  EXPECT_EQ(copper.eos.where.line, 5);
  EXPECT_EQ(copper.strength.kind, StrengthKind::Elastic);
  EXPECT_DOUBLE_EQ(copper.thermal.specific_heat, 383);
  EXPECT_DOUBLE_EQ(copper.thermal.taylor_quinney, 0.9);

  const Material& air = model.materials[2];
  EXPECT_EQ(air.eos.kind, EosKind::IdealGas);
  EXPECT_DOUBLE_EQ(air.eos.gamma, 1.4);
  EXPECT_EQ(air.strength.kind, StrengthKind::None);
  EXPECT_DOUBLE_EQ(air.shear_modulus, 0.0);
}

TEST(DeckParse, BodiesAndConditions) {
  const Model model = parse_deck("cases/taylor.toml", memory_reader(complete_files()));
  ASSERT_EQ(model.bodies.size(), 4u);

  const Body& bar = model.bodies[0];
  EXPECT_EQ(bar.name, "bar");
  EXPECT_EQ(bar.material, 1);
  EXPECT_EQ(bar.method, Method::Sph);
  EXPECT_DOUBLE_EQ(bar.spacing, 0.4e-3);
  EXPECT_EQ(bar.distribution, Distribution::Cylindrical);
  EXPECT_EQ(bar.velocity, (Vec3{0, 0, -190}));
  EXPECT_EQ(bar.shape.kind, ShapeKind::Cylinder);
  EXPECT_EQ(bar.shape.axis, (Vec3{0, 0, -1}));  // normalised
  EXPECT_EQ(bar.shape.base, (Vec3{0, 0, 0}));   // default
  EXPECT_DOUBLE_EQ(bar.shape.inner_radius, 0.0);
  EXPECT_EQ(bar.where.line, 48);
  EXPECT_EQ(bar.shape.where.line, 52);

  const Body& anvil = model.bodies[1];
  EXPECT_EQ(anvil.material, 0);
  EXPECT_EQ(anvil.distribution, Distribution::Lattice);  // default
  EXPECT_EQ(anvil.velocity, (Vec3{0, 0, 0}));
  EXPECT_EQ(anvil.shape.min, (Vec3{-0.02, -0.02, -0.01}));
  EXPECT_EQ(anvil.shape.max, (Vec3{0.02, 0.02, 0}));

  const Shape& nose = model.bodies[2].shape;
  EXPECT_EQ(nose.kind, ShapeKind::Revolved);
  ASSERT_EQ(nose.profile.size(), 3u);
  EXPECT_EQ(nose.profile[1], (std::array<double, 2>{0.01, 0.005}));
  EXPECT_EQ(nose.base, (Vec3{0, 0, 0.1}));
  EXPECT_EQ(nose.axis, (Vec3{0, 0, 1}));

  EXPECT_EQ(model.bodies[3].shape.kind, ShapeKind::Sphere);
  EXPECT_EQ(model.bodies[3].shape.center, (Vec3{0, 0, 0}));

  ASSERT_EQ(model.walls.size(), 1u);
  EXPECT_DOUBLE_EQ(model.walls[0].normal[1], 0.6);
  EXPECT_DOUBLE_EQ(model.walls[0].normal[2], 0.8);
  EXPECT_DOUBLE_EQ(model.walls[0].friction, 0.0);
  EXPECT_DOUBLE_EQ(model.walls[0].penalty, 1.0);

  ASSERT_EQ(model.boundaries.size(), 1u);
  EXPECT_EQ(model.boundaries[0].body, 1);
  EXPECT_EQ(model.boundaries[0].fix, (std::array<bool, 3>{true, false, true}));
  ASSERT_TRUE(model.boundaries[0].region.has_value());
  EXPECT_EQ(model.boundaries[0].region->kind, ShapeKind::Box);

  ASSERT_EQ(model.initials.size(), 1u);
  EXPECT_EQ(model.initials[0].body, 3);
  EXPECT_EQ(model.initials[0].internal_energy, 0.125);
  EXPECT_FALSE(model.initials[0].velocity.has_value());
  EXPECT_FALSE(model.initials[0].region.has_value());
}

TEST(DeckParse, SourcesListDeckThenIncludes) {
  const Model model = parse_deck("cases/taylor.toml", memory_reader(complete_files()));
  ASSERT_EQ(model.sources.size(), 2u);
  EXPECT_EQ(model.sources[0], (std::pair<std::string, std::string>{"cases/taylor.toml", kCompleteDeck}));
  EXPECT_EQ(model.sources[1].first, "cases/materials/copper.toml");
  EXPECT_EQ(model.sources[1].second, kCopperFile);
}

TEST(DeckParse, SourceDigestIsStableAndFollowsTheText) {
  const Model model = parse_deck("cases/taylor.toml", memory_reader(complete_files()));
  const std::string digest = source_digest(model);
  ASSERT_EQ(digest.size(), 16u);
  EXPECT_EQ(digest.find_first_not_of("0123456789abcdef"), std::string::npos);
  EXPECT_EQ(source_digest(parse_deck("cases/taylor.toml", memory_reader(complete_files()))), digest);

  Files edited = complete_files();
  edited["cases/materials/copper.toml"] += "# a comment changes the digest\n";
  EXPECT_NE(source_digest(parse_deck("cases/taylor.toml", memory_reader(edited))), digest);

  EXPECT_EQ(source_digest(Model{}), "cbf29ce484222325");  // FNV-1a 64 offset basis: nothing hashed
}

// ---------------------------------------------------------------- defaults and output dir

const char* const kMinimalDeck = R"([run]
end_time = 1e-5
)";

TEST(DeckParse, WallClockCheckpointInterval) {
  const auto parsed = [](const std::string& line) {
    const std::string deck = std::string(kMinimalDeck) + "[checkpoint]\n" + line + "\n";
    return parse_deck("runs/wall.toml", memory_reader({{"runs/wall.toml", deck}})).checkpoint.wall_interval;
  };
  EXPECT_EQ(parsed("wall_interval = 600"), 600.0);
  EXPECT_EQ(parsed("wall_interval = 0"), 0.0);  // none
  EXPECT_THROW(parsed("wall_interval = -1"), hvi::InputError);
}

TEST(DeckParse, MinimalDeckTakesDefaults) {
  const Model model = parse_deck("runs/minimal.toml", memory_reader({{"runs/minimal.toml", kMinimalDeck}}));
  EXPECT_EQ(model.title, "");
  EXPECT_FALSE(model.run.cfl.has_value());
  EXPECT_DOUBLE_EQ(model.effective_cfl(), 0.3);
  EXPECT_FALSE(model.run.max_steps.has_value());
  EXPECT_EQ(model.output.dir, "out/minimal");
  EXPECT_TRUE(model.output.fields.empty());
  EXPECT_FALSE(model.checkpoint.interval.has_value());
  EXPECT_EQ(model.checkpoint.wall_interval, 3600.0);  // an hour of wall time at most lost to an exception
  EXPECT_EQ(model.checkpoint.keep, 2);
  EXPECT_EQ(model.sph.kernel, KernelKind::CubicSpline);
  EXPECT_EQ(model.sph.formulation, Formulation::Symmetric);
  EXPECT_EQ(model.sph.h_update, SmoothingUpdate::Divergence);
  EXPECT_TRUE(model.materials.empty());
  EXPECT_TRUE(model.bodies.empty());
  EXPECT_EQ(model.sources.size(), 1u);
}

TEST(DeckParse, FemElementAndCflDefaults) {
  EXPECT_DOUBLE_EQ(parse_deck("runs/minimal.toml", memory_reader({{"runs/minimal.toml", kMinimalDeck}})).fem_cfl(),
                   0.67);
  const Files files = {{"runs/minimal.toml", std::string(kMinimalDeck) + "[fem]\nelement = \"bbar\"\n"}};
  EXPECT_EQ(parse_deck("runs/minimal.toml", memory_reader(files)).fem.element, ElementKind::BBar);
  const Files assumed = {{"runs/minimal.toml", std::string(kMinimalDeck) + "[fem]\nelement = \"assumed_strain\"\n"}};
  EXPECT_EQ(parse_deck("runs/minimal.toml", memory_reader(assumed)).fem.element, ElementKind::AssumedStrain);
  const Files erosion = {{"runs/minimal.toml", std::string(kMinimalDeck) +
                                                   "[fem]\nerosion = { failed = false, plastic_strain = 1.5, "
                                                   "time_step = 1e-9 }\n"}};
  const FemSettings fem = parse_deck("runs/minimal.toml", memory_reader(erosion)).fem;
  EXPECT_FALSE(fem.erode_failed);
  EXPECT_DOUBLE_EQ(fem.erosion_plastic_strain, 1.5);
  EXPECT_DOUBLE_EQ(fem.erosion_time_step, 1e-9);
  const FemSettings defaults =
      parse_deck("runs/minimal.toml", memory_reader({{"runs/minimal.toml", kMinimalDeck}})).fem;
  EXPECT_TRUE(defaults.erode_failed);
  EXPECT_EQ(defaults.erosion_plastic_strain, HUGE_VAL);
  EXPECT_EQ(defaults.erosion_time_step, 0.0);
}

TEST(DeckParse, OutputDirFromDeckAsTyped) {
  const Files files = {{"runs/minimal.toml", std::string(kMinimalDeck) + "[output]\ndir = \"results/a\"\n"}};
  EXPECT_EQ(parse_deck("runs/minimal.toml", memory_reader(files)).output.dir, "results/a");
}

TEST(DeckParse, OutputDirFromCommandLineWins) {
  const Files files = {{"runs/minimal.toml", std::string(kMinimalDeck) + "[output]\ndir = \"results/a\"\n"}};
  ParseOptions options;
  options.output_dir = "cli/out";
  EXPECT_EQ(parse_deck("runs/minimal.toml", memory_reader(files), options).output.dir, "cli/out");
}

// ---------------------------------------------------------------- include resolution

const char* const kGasFile = R"(density = 1.2
[eos]
kind = "ideal_gas"
gamma = 1.4
[strength]
kind = "none"
)";

std::string deck_including(const std::string& include) {
  return std::string(kMinimalDeck) + "[[material]]\nname = \"gas\"\ninclude = \"" + include + "\"\n";
}

TEST(DeckParse, IncludeFromDeckFolderFirst) {
  const Files files = {{"cases/deck.toml", deck_including("materials/gas.toml")},
                       {"cases/materials/gas.toml", kGasFile},
                       {"lib/materials/gas.toml", kGasFile}};
  ParseOptions options;
  options.include_dirs = {"lib"};
  const Model model = parse_deck("cases/deck.toml", memory_reader(files), options);
  EXPECT_EQ(model.materials.at(0).file, "cases/materials/gas.toml");
}

TEST(DeckParse, IncludeFromIncludeDirsInOrder) {
  const Files files = {{"cases/deck.toml", deck_including("materials/gas.toml")},
                       {"lib2/materials/gas.toml", kGasFile},
                       {"lib3/materials/gas.toml", kGasFile}};
  ParseOptions options;
  options.include_dirs = {"lib1", "lib2", "lib3"};
  const Model model = parse_deck("cases/deck.toml", memory_reader(files), options);
  EXPECT_EQ(model.materials.at(0).file, "lib2/materials/gas.toml");
  ASSERT_EQ(model.sources.size(), 2u);
  EXPECT_EQ(model.sources[1].first, "lib2/materials/gas.toml");
}

TEST(DeckParse, IncludeAbsolutePathAsIs) {
  const Files files = {{"deck.toml", deck_including("/opt/gas.toml")}, {"/opt/gas.toml", kGasFile}};
  EXPECT_EQ(parse_deck("deck.toml", memory_reader(files)).materials.at(0).file, "/opt/gas.toml");
}

TEST(DeckParse, FileIncludedTwiceIsReadOnce) {
  const std::string deck =
      deck_including("gas.toml") + "[[material]]\nname = \"gas2\"\ninclude = \"gas.toml\"\n";
  const Files files = {{"deck.toml", deck}, {"gas.toml", kGasFile}};
  const Model model = parse_deck("deck.toml", memory_reader(files));
  EXPECT_EQ(model.materials.size(), 2u);
  EXPECT_EQ(model.sources.size(), 2u);
}

// ---------------------------------------------------------------- real files

TEST(DeckParse, ReadsRealFilesWithDefaultIncludeDirs) {
  ParseOptions options;
  options.include_dirs = default_include_dirs();
  const std::string path = std::string(HVI_TEST_DATA) + "/decks/taylor_small.toml";
  const Model model = parse_deck(path, local_file_reader(), options);
  EXPECT_EQ(model.title, "Taylor anvil, OFHC copper, 190 m/s");
  ASSERT_EQ(model.materials.size(), 2u);
  // copper from a decks/ folder of the search path (none beside the deck), gas from beside the deck.
  EXPECT_TRUE(model.materials[0].file.ends_with("/decks/materials/copper_linear_hardening.toml"))
      << model.materials[0].file;
  EXPECT_EQ(model.materials[1].file, std::string(HVI_TEST_DATA) + "/decks/materials/test_gas.toml");
  EXPECT_EQ(model.materials[0].strength.kind, StrengthKind::LinearHardening);
  EXPECT_EQ(model.bodies.at(0).material, 0);
  EXPECT_EQ(model.output.dir, "out/taylor_small");
  EXPECT_EQ(model.sources.size(), 3u);
}

TEST(DeckParse, LocalReaderReturnsNothingForMissingFileOrFolder) {
  const FileReader read = local_file_reader();
  EXPECT_FALSE(read(std::string(HVI_TEST_DATA) + "/decks/no_such_file.toml").has_value());
  EXPECT_FALSE(read(std::string(HVI_TEST_DATA) + "/decks").has_value());
}

TEST(DeckParse, EveryShippedMaterialFileParses) {
  int count = 0;
  for (const auto& entry : std::filesystem::directory_iterator(HVI_SOURCE_DIR "/decks/materials")) {
    if (entry.path().extension() != ".toml") continue;
    SCOPED_TRACE(entry.path().string());
    const Files files = {{"deck.toml", deck_including(entry.path().string())},
                         {entry.path().string(), *local_file_reader()(entry.path().string())}};
    const Model model = parse_deck("deck.toml", memory_reader(files));
    const Material& material = model.materials.at(0);
    EXPECT_GT(material.density, 0.0);
    if (material.strength.kind != StrengthKind::None) {
      EXPECT_GT(material.shear_modulus, 0.0);
    }
    ++count;
  }
  EXPECT_GE(count, 5);
}

TEST(DeckParse, ShippedMaterialValues) {
  ParseOptions options;
  options.include_dirs = {HVI_SOURCE_DIR "/decks"};
  const auto material = [&](const std::string& file) {
    const Files deck = {{"deck.toml", deck_including("materials/" + file)}};
    const FileReader files = local_file_reader();
    const FileReader read = [&](const std::string& path) {
      return path == "deck.toml" ? std::optional<std::string>(deck.at(path)) : files(path);
    };
    return parse_deck("deck.toml", read, options).materials.at(0);
  };
  const Material steel = material("steel_elastic.toml");
  EXPECT_NEAR(steel.shear_modulus, 80.77e9, 0.01e9);
  EXPECT_NEAR(steel.eos.bulk_modulus, 175e9, 1e6);
  const Material copper = material("copper_linear_hardening.toml");
  EXPECT_DOUBLE_EQ(copper.shear_modulus, 46e9);
  EXPECT_DOUBLE_EQ(copper.eos.c0, 3940);
  EXPECT_DOUBLE_EQ(copper.strength.yield_stress, 90e6);
  const Material aluminium = material("aluminium_6061_linear_hardening.toml");
  EXPECT_DOUBLE_EQ(aluminium.density, 2703);
  EXPECT_DOUBLE_EQ(aluminium.strength.yield_stress, 290e6);
}

}  // namespace
}  // namespace hvi::deck
