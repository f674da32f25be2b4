// The hexahedral-mesh shapes of a [[body]]: plate_with_hole (thesis 4.4.2), the graded box and
// mesh_file, parsed, meshed, and their bad values reported at file, line, column and key; a body's
// own element formulation.
#include <gtest/gtest.h>

#include <map>

#include "hvi/deck/parser.hpp"
#include "hvi/geometry/hex_mesh_generators.hpp"
#include "deck_test_support.hpp"

namespace hvi::deck {
namespace {

// A deck whose line 15 is `shape` and line 14 `spacing`.
std::string deck_with_shape(const std::string& shape, const std::string& spacing = "1e-3") {
  return "[run]\n"
         "end_time = 1e-5\n"
         "\n"
         "[[material]]\n"
         "name = \"steel\"\n"
         "density = 7800\n"
         "elastic = { shear_modulus = 79e9 }\n"
         "eos = { kind = \"linear\", bulk_modulus = 160e9 }\n"
         "strength = { kind = \"elastic\" }\n"
         "\n"
         "[[body]]\n"
         "name = \"plate\"\n"
         "material = \"steel\"\n"
         "method = \"fem\"\n"
         "spacing = " + spacing + "\n"
         "shape = " + shape + "\n";
}

Model parse_shape_deck(const std::string& shape, const std::string& deck_path = "deck.toml") {
  return parse_deck(deck_path, memory_reader({{deck_path, deck_with_shape(shape)}}));
}

// Expects an InputError at line 16, at the column where `at` starts in "shape = <shape>".
void expect_shape_error(const std::string& shape, const std::string& at, const std::string& key,
                        const std::string& message, const std::string& spacing = "1e-3") {
  try {
    parse_deck("deck.toml", memory_reader({{"deck.toml", deck_with_shape(shape, spacing)}}));
    ADD_FAILURE() << "no InputError; expected '" << message << "'";
  } catch (const InputError& error) {
    const std::string line = "shape = " + shape;
    EXPECT_EQ(error.where().file, "deck.toml");
    EXPECT_EQ(error.where().line, 16) << error.what();
    EXPECT_EQ(error.where().column, static_cast<int>(line.find(at)) + 1) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(error.message().find(message), std::string::npos) << error.what();
  }
}

const std::string kPlate =
    "{ kind = \"plate_with_hole\", size = [0.25, 0.2], thickness = 0.025, hole_radius = 0.015, "
    "center = [0, 0, 0.1], normal = [0, 0, 2], bias = 1.2, layers = 5 }";

TEST(DeckMeshShapes, PlateWithHoleIsParsedAndMeshed) {
  const Model model = parse_shape_deck(kPlate);
  const Shape& shape = model.bodies.at(0).shape;
  EXPECT_EQ(shape.kind, ShapeKind::PlateWithHole);
  EXPECT_EQ(shape.size, (std::array<double, 2>{0.25, 0.2}));
  EXPECT_EQ(shape.thickness, 0.025);
  EXPECT_EQ(shape.hole_radius, 0.015);
  EXPECT_EQ(shape.center, (Vec3{0, 0, 0.1}));
  EXPECT_EQ(shape.axis, (Vec3{0, 0, 1}));  // normalised
  EXPECT_EQ(shape.bias, 1.2);
  EXPECT_EQ(shape.layers, 5);
  EXPECT_FALSE(shape.radial_elements);

  const auto mesh = geometry::generate_hex_mesh(model.bodies.at(0));
  const auto quality = geometry::measure_hex_mesh(mesh);
  EXPECT_GT(quality.min_jacobian, 0.0);
  EXPECT_EQ(quality.elements % 5, 0u);  // 5 layers
  EXPECT_NEAR(quality.volume, (0.25 * 0.2 - 3.14159265 * 0.015 * 0.015) * 0.025, 1e-3 * quality.volume);
}

TEST(DeckMeshShapes, PlateDefaults) {
  const Shape shape =
      parse_shape_deck("{ kind = \"plate_with_hole\", size = [0.1, 0.1], thickness = 0.01, hole_radius = 0.01 }")
          .bodies.at(0)
          .shape;
  EXPECT_EQ(shape.bias, 1.1);
  EXPECT_EQ(shape.axis, (Vec3{0, 0, 1}));
  EXPECT_EQ(shape.center, (Vec3{0, 0, 0}));
  EXPECT_FALSE(shape.layers);
}

TEST(DeckMeshShapes, PlateErrors) {
  const std::string head = "{ kind = \"plate_with_hole\", size = [0.25, 0.3], thickness = 0.025, ";
  expect_shape_error(head + "hole_radius = -0.01 }", "-0.01", "shape.hole_radius", "must be > 0");
  expect_shape_error(head + "hole_radius = 0.2 }", "0.2 }", "shape.hole_radius",
                     "must be smaller than half the plate's smaller side (0.125), got 0.2");
  expect_shape_error(head + "hole_radius = 0.01, bias = 1.1, radial_elements = 8 }", "8 }", "shape.radial_elements",
                     "give either bias or radial_elements, not both");
  expect_shape_error(head + "hole_radius = 0.01, bias = 0.9 }", "0.9", "shape.bias", "must be >= 1");
  expect_shape_error(head + "hole_radius = 0.01, layers = 0 }", "0 }", "shape.layers", "must be in [1, 1e+06], got 0");
  expect_shape_error("{ kind = \"plate_with_hole\", size = [0.25, -0.3], thickness = 0.025, hole_radius = 0.01 }",
                     "[0.25", "shape.size", "both in-plane sizes must be > 0");
  expect_shape_error("{ kind = \"plate_with_hole\", thickness = 0.025, hole_radius = 0.01 }", "{", "shape.size",
                     "missing required key");
  expect_shape_error(head + "hole_radius = 0.01, radius = 0.01 }", "radius = 0.01 }", "shape.radius",
                     "unknown key 'radius'");
}

TEST(DeckMeshShapes, SpacingCoarserThanThePlate) {
  const std::string thin = "{ kind = \"plate_with_hole\", size = [0.25, 0.3], thickness = 0.025, hole_radius = 0.01 }";
  const std::string narrow = "{ kind = \"plate_with_hole\", size = [0.25, 0.3], thickness = 0.025, hole_radius = 0.12 }";
  for (const auto& [shape, what] : {std::pair{thin, "the plate's thickness (0.025)"},
                                    std::pair{narrow, "the plate's ligament between hole and edge (0.005)"}}) {
    try {
      parse_deck("deck.toml", memory_reader({{"deck.toml", deck_with_shape(shape, "0.03")}}));
      ADD_FAILURE() << "no InputError";
    } catch (const InputError& error) {
      EXPECT_EQ(error.where().line, 15) << error.what();
      EXPECT_EQ(error.where().column, 11) << error.what();
      EXPECT_EQ(error.key(), "body.spacing");
      EXPECT_NE(error.message().find(std::string("is larger than ") + what), std::string::npos) << error.what();
    }
  }
}

const std::string kGradedBox =
    "{ kind = \"box\", min = [-0.125, -0.125, -0.025], max = [0.125, 0.125, 0], "
    "grading = { center = [0.01, 0, 0], ratio = [1.1, 1.15, 1] } }";

TEST(DeckMeshShapes, BoxGradingIsParsedAndMeshed) {
  const Model model = parse_shape_deck(kGradedBox);
  const Shape& shape = model.bodies.at(0).shape;
  EXPECT_EQ(shape.kind, ShapeKind::Box);
  ASSERT_TRUE(shape.grading);
  EXPECT_EQ(shape.grading->center, (Vec3{0.01, 0, 0}));
  EXPECT_EQ(shape.grading->ratio, (Vec3{1.1, 1.15, 1}));
  const auto mesh = geometry::generate_hex_mesh(model.bodies.at(0));
  const auto quality = geometry::measure_hex_mesh(mesh);
  EXPECT_NEAR(quality.volume, 0.25 * 0.25 * 0.025, 1e-12 * quality.volume);
  EXPECT_NEAR(quality.min_edge, 1e-3, 1e-12);
  EXPECT_GT(quality.max_edge, 10e-3);
  EXPECT_LT(quality.elements, 60u * 50u * 25u);

  // Without `center` the grading centres on the middle of the box; without `grading` there is none.
  const Shape middle =
      parse_shape_deck("{ kind = \"box\", min = [0, 0, 0], max = [0.2, 0.1, 0.02], grading = { ratio = [1.1, 1, 1] } }")
          .bodies.at(0)
          .shape;
  EXPECT_EQ(middle.grading->center, (Vec3{0.1, 0.05, 0.01}));
  EXPECT_FALSE(parse_shape_deck("{ kind = \"box\", min = [0, 0, 0], max = [0.2, 0.1, 0.02] }").bodies.at(0).shape.grading);
}

TEST(DeckMeshShapes, BoxGradingErrors) {
  const std::string head = "{ kind = \"box\", min = [0, 0, 0], max = [0.2, 0.1, 0.02], grading = { ";
  expect_shape_error(head + "ratio = [1.1, 0.9, 1] } }", "0.9", "grading.ratio", "the y ratio must be in [1, 2], got 0.9");
  expect_shape_error(head + "ratio = [2.5, 1, 1] } }", "2.5", "grading.ratio", "the x ratio must be in [1, 2], got 2.5");
  expect_shape_error(head + "ratio = [1.1, 1] } }", "[1.1, 1]", "grading.ratio", "expected an array of 3 numbers");
  expect_shape_error(head + "center = [0.1, 0.05, 0.03], ratio = [1.1, 1.1, 1.1] } }", "0.03", "grading.center",
                     "must lie inside the box: z = 0.03 is outside [0, 0.02]");
  expect_shape_error(head + "center = [-0.1, 0.05, 0], ratio = [1.1, 1.1, 1.1] } }", "-0.1", "grading.center",
                     "must lie inside the box: x = -0.1 is outside [0, 0.2]");
  expect_shape_error(head + "center = [0.1, 0.05, 0] } }", "{ center", "grading.ratio", "missing required key 'ratio'");
  expect_shape_error(head + "ratios = [1.1, 1, 1] } }", "ratios", "grading.ratios", "unknown key 'ratios'");
  expect_shape_error("{ kind = \"box\", min = [0, 0, 0], max = [0.2, 0.1, 0.02], grading = 1.1 }", "1.1", "shape.grading",
                     "expected a table");
  // A centre less than a spacing (1 mm) inside a face, on a graded axis.
  expect_shape_error(head + "center = [0.1, 0.0996, 0], ratio = [1.1, 1.1, 1.1] } }", "0.0996", "grading.center",
                     "lies 0.0004 from a face of the box in y, less than the spacing 0.001");
  expect_shape_error("{ kind = \"box\", min = [0, 0, 0], max = [0.2, 0.1, 0.0015], grading = { ratio = [1, 1, 1.1] } }",
                     "{ ratio", "grading.center", "the default (the middle of the box) lies 0.00075 from a face");
}

// Reads `deck`, expecting an InputError at `line` and the column where `at` starts on that line.
void expect_deck_error(const std::string& deck, int line, const std::string& at, const std::string& key,
                       const std::string& message) {
  try {
    parse_deck("deck.toml", memory_reader({{"deck.toml", deck}}));
    ADD_FAILURE() << "no InputError; expected '" << message << "'";
  } catch (const InputError& error) {
    std::size_t start = 0;
    for (int l = 1; l < line; ++l) start = deck.find('\n', start) + 1;
    const std::string text = deck.substr(start, deck.find('\n', start) - start);
    EXPECT_EQ(error.where().line, line) << error.what();
    EXPECT_EQ(error.where().column, static_cast<int>(text.find(at)) + 1) << error.what();
    EXPECT_EQ(error.key(), key) << error.what();
    EXPECT_NE(error.message().find(message), std::string::npos) << error.what();
  }
}

TEST(DeckMeshShapes, BoxGradingOnlyForFemBodies) {
  // SPH particles fill the box on a uniform lattice: a grading there would be silently ignored.
  std::string sph = deck_with_shape(kGradedBox);
  sph.replace(sph.find("method = \"fem\""), 14, "method = \"sph\"");
  expect_deck_error(sph, 16, "{ center", "shape.grading", "it needs method = \"fem\"");
  // A region has no mesh to grade.
  const std::string region = deck_with_shape("{ kind = \"box\", min = [0, 0, 0], max = [0.1, 0.1, 0.01] }") +
                             "\n[[boundary]]\nbody = \"plate\"\nfix = [\"z\"]\n"
                             "region = { kind = \"box\", min = [0, 0, 0], max = [1, 1, 1], grading = { ratio = [1.1, 1, 1] } }\n";
  expect_deck_error(region, 21, "{ ratio", "region.grading", "a region has no mesh");
}

// [[body]] element: an FE body's own hexahedron, else [fem] element; only for FE bodies.
TEST(DeckMeshShapes, BodyElementOverridesTheFemElement) {
  const std::string box = "{ kind = \"box\", min = [0, 0, 0], max = [0.1, 0.1, 0.01] }";
  const std::string two = deck_with_shape(box) + "element = \"bbar\"\n" +
                          "\n[[body]]\nname = \"sphere\"\nmaterial = \"steel\"\nmethod = \"fem\"\nspacing = 1e-3\n"
                          "shape = { kind = \"sphere\", radius = 0.005, center = [0, 0, 0.02] }\n";
  const Model model = parse_deck("deck.toml", memory_reader({{"deck.toml", two}}));
  EXPECT_EQ(model.element_of(model.bodies.at(0)), ElementKind::BBar);
  EXPECT_EQ(model.element_of(model.bodies.at(1)), ElementKind::OnePoint);
  const Model bbar = parse_deck("deck.toml", memory_reader({{"deck.toml", "[fem]\nelement = \"bbar\"\n" + two}}));
  EXPECT_EQ(bbar.element_of(bbar.bodies.at(1)), ElementKind::BBar);
  expect_deck_error(deck_with_shape(box) + "element = \"full\"\n", 17, "\"full\"", "body.element", "one_point");
  std::string sph = deck_with_shape(box) + "element = \"bbar\"\n";
  sph.replace(sph.find("method = \"fem\""), 14, "method = \"sph\"");
  expect_deck_error(sph, 17, "\"bbar\"", "body.element", "it needs method = \"fem\"");
}

// [[body]] hourglass (LS-DYNA's HGID per part): its keys replace [fem] hourglass's for that body; a
// key it leaves out comes from [fem]; other bodies keep [fem]'s.
TEST(DeckMeshShapes, BodyHourglassOverridesTheFemHourglass) {
  const std::string box = "{ kind = \"box\", min = [0, 0, 0], max = [0.1, 0.1, 0.01] }";
  const std::string sphere = "\n[[body]]\nname = \"sphere\"\nmaterial = \"steel\"\nmethod = \"fem\"\nspacing = 1e-3\n"
                             "shape = { kind = \"sphere\", radius = 0.005, center = [0, 0, 0.02] }\n";
  const std::string fem = "[fem]\nhourglass = { kind = \"stiffness\", coefficient = 0.05 }\n";
  const Model model = parse_deck(
      "deck.toml", memory_reader({{"deck.toml", fem + deck_with_shape(box) + "hourglass = { coefficient = 0.02 }\n" + sphere}}));
  const FemSettings plate = model.fem_of(model.bodies.at(0)), ball = model.fem_of(model.bodies.at(1));
  EXPECT_EQ(plate.hourglass, HourglassKind::Stiffness);
  EXPECT_DOUBLE_EQ(plate.hourglass_coefficient, 0.02);
  EXPECT_EQ(ball.hourglass, HourglassKind::Stiffness);
  EXPECT_DOUBLE_EQ(ball.hourglass_coefficient, 0.05);
  const Model viscous = parse_deck(
      "deck.toml", memory_reader({{"deck.toml", fem + deck_with_shape(box) + "hourglass = { kind = \"viscous\" }\n"}}));
  EXPECT_EQ(viscous.fem_of(viscous.bodies.at(0)).hourglass, HourglassKind::Viscous);
  EXPECT_DOUBLE_EQ(viscous.fem_of(viscous.bodies.at(0)).hourglass_coefficient, 0.05);
  expect_deck_error(deck_with_shape(box) + "hourglass = { kind = \"tied\" }\n", 17, "\"tied\"", "hourglass.kind",
                    "viscous");
  expect_deck_error(deck_with_shape(box) + "hourglass = { coefficient = -1 }\n", 17, "-1", "hourglass.coefficient",
                    "");
  expect_deck_error(deck_with_shape(box) + "hourglass = { scale = 1 }\n", 17, "scale", "hourglass.scale",
                    "unknown");
  std::string sph = deck_with_shape(box) + "hourglass = { coefficient = 0.02 }\n";
  sph.replace(sph.find("method = \"fem\""), 14, "method = \"sph\"");
  expect_deck_error(sph, 17, "{ coefficient", "body.hourglass", "it needs method = \"fem\"");
}

TEST(DeckMeshShapes, MeshFileResolvesAgainstTheDeckFolder) {
  const Shape gmsh = parse_shape_deck("{ kind = \"mesh_file\", file = \"plate.msh\" }", "cases/deck.toml").bodies.at(0).shape;
  EXPECT_EQ(gmsh.kind, ShapeKind::MeshFile);
  EXPECT_EQ(gmsh.mesh_file, "cases/plate.msh");
  EXPECT_EQ(gmsh.mesh_format, MeshFormat::Gmsh);
  const Shape keyword = parse_shape_deck("{ kind = \"mesh_file\", file = \"/abs/plate.k\" }", "cases/deck.toml").bodies.at(0).shape;
  EXPECT_EQ(keyword.mesh_file, "/abs/plate.k");
  EXPECT_EQ(keyword.mesh_format, MeshFormat::LsDyna);
  const Shape given = parse_shape_deck("{ kind = \"mesh_file\", file = \"mesh.txt\", format = \"lsdyna\" }").bodies.at(0).shape;
  EXPECT_EQ(given.mesh_format, MeshFormat::LsDyna);
}

TEST(DeckMeshShapes, MeshFileErrors) {
  expect_shape_error("{ kind = \"mesh_file\", file = \"mesh.txt\" }", "\"mesh.txt\"", "shape.file",
                     "cannot tell the mesh format from the extension '.txt'");
  expect_shape_error("{ kind = \"mesh_file\", file = \"a.msh\", format = \"abaqus\" }", "\"abaqus\"", "shape.format",
                     "abaqus");
  expect_shape_error("{ kind = \"mesh_file\" }", "{", "shape.file", "missing required key");
}

TEST(DeckMeshShapes, MeshFileBodyIsRead) {
  const std::string file = std::string(HVI_TEST_DATA) + "/meshes/block_2x1x1.k";
  const Model model = parse_shape_deck("{ kind = \"mesh_file\", file = \"" + file + "\" }");
  const auto mesh = geometry::generate_hex_mesh(model.bodies.at(0));
  EXPECT_EQ(mesh.element.size(), 2u);
  EXPECT_DOUBLE_EQ(geometry::measure_hex_mesh(mesh).volume, 2.0);
}

}  // namespace
}  // namespace hvi::deck

namespace hvi::deck {
namespace {

TEST(DeckMeshShapes, PerforatedPlateIsParsedAndMeshed) {
  const Model model = parse_shape_deck(
      "{ kind = \"perforated_plate\", holes = [2, 3], pitch = 0.02, thickness = 0.004, hole_radius = 0.005, "
      "center = [0, 0, -0.002], bias = 1.15 }");
  const Shape& s = model.bodies[0].shape;
  EXPECT_EQ(s.kind, ShapeKind::PerforatedPlate);
  EXPECT_EQ(s.holes[0], 2);
  EXPECT_EQ(s.holes[1], 3);
  EXPECT_DOUBLE_EQ(s.size[0], 0.04);
  EXPECT_DOUBLE_EQ(s.size[1], 0.06);
  EXPECT_GT(geometry::generate_hex_mesh(model.bodies[0]).element.size(), 0u);
}

TEST(DeckMeshShapes, PerforatedPlateErrors) {
  const std::string head = "{ kind = \"perforated_plate\", ";
  expect_shape_error(head + "holes = [2, 0.5], pitch = 0.02, thickness = 0.004, hole_radius = 0.005 }",
                     "[2, 0.5]", "shape.holes", "whole numbers");
  expect_shape_error(head + "holes = [2, 2], pitch = 0.02, thickness = 0.004, hole_radius = 0.01 }", "0.01 }",
                     "shape.hole_radius", "half the pitch");
  expect_shape_error(head + "holes = [2, 2], thickness = 0.004, hole_radius = 0.005 }", "{", "shape.pitch",
                     "required");
}

}  // namespace
}  // namespace hvi::deck
