// The hexahedral-mesh shapes of a [[body]]: plate_with_hole (thesis 4.4.2) and mesh_file, parsed,
// meshed, and their bad values reported at file, line, column and key.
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
