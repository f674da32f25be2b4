// Gmsh .msh 4.1 and LS-DYNA keyword import: the 2 x 1 x 1 block of tests/data/meshes read back
// node by node, and malformed files rejected at the right line.
#include <gtest/gtest.h>

#include <string>

#include "hvi/core/error.hpp"
#include "hvi/geometry/hex_mesh_import.hpp"

namespace {

using hvi::deck::MeshFormat;
using hvi::geometry::HexMesh;

const std::string kMeshes = std::string(HVI_TEST_DATA) + "/meshes/";

// Both hexahedra of the block, as the files number their nodes (bottom 1-6, top 7-12).
void expect_block(const HexMesh& mesh) {
  ASSERT_EQ(mesh.node.size(), 12u);  // the unused node is dropped
  ASSERT_EQ(mesh.element.size(), 2u);
  for (std::size_t n = 0; n < 12; ++n) {
    EXPECT_EQ(mesh.file_node_id[n], static_cast<std::int64_t>(n + 1));
    EXPECT_DOUBLE_EQ(mesh.node[n][0], static_cast<double>(n % 3));
    EXPECT_DOUBLE_EQ(mesh.node[n][1], static_cast<double>((n / 3) % 2));
    EXPECT_DOUBLE_EQ(mesh.node[n][2], static_cast<double>(n / 6));
  }
  const hvi::geometry::HexNodes first{0, 1, 4, 3, 6, 7, 10, 9}, second{1, 2, 5, 4, 7, 8, 11, 10};
  EXPECT_EQ(mesh.element[0], first);
  EXPECT_EQ(mesh.element[1], second);
  EXPECT_EQ(mesh.file_element_id, (std::vector<std::int64_t>{1, 2}));
  const auto q = measure_hex_mesh(mesh);
  EXPECT_DOUBLE_EQ(q.volume, 2.0);
  EXPECT_DOUBLE_EQ(q.min_jacobian, 0.125);
  EXPECT_DOUBLE_EQ(q.max_jacobian, 0.125);
}

TEST(MeshImport, GmshBlock) { expect_block(hvi::geometry::read_mesh_file(kMeshes + "block_2x1x1.msh", MeshFormat::Gmsh)); }

TEST(MeshImport, LsDynaFixedWidthBlock) {
  expect_block(hvi::geometry::read_mesh_file(kMeshes + "block_2x1x1.k", MeshFormat::LsDyna));
}

TEST(MeshImport, LsDynaFreeFormatAndTwoCardElements) {
  expect_block(hvi::geometry::read_mesh_file(kMeshes + "block_2x1x1_free.k", MeshFormat::LsDyna));
}

TEST(MeshImport, MissingFileNamesIt) {
  try {
    hvi::geometry::read_mesh_file(kMeshes + "nowhere.msh", MeshFormat::Gmsh);
    ADD_FAILURE() << "no InputError";
  } catch (const hvi::InputError& error) {
    EXPECT_EQ(error.where().file, kMeshes + "nowhere.msh");
    EXPECT_NE(error.message().find("cannot read"), std::string::npos);
  }
}

struct Bad {
  const char* text;
  int line;
  const char* message;  // a part of the message
};

void expect_bad(HexMesh (*parse)(const std::string&, const std::string&), const Bad& bad) {
  try {
    parse(std::string(bad.text).substr(1), "bad.mesh");
    ADD_FAILURE() << "no InputError; expected '" << bad.message << "'";
  } catch (const hvi::InputError& error) {
    EXPECT_EQ(error.where().file, "bad.mesh");
    EXPECT_EQ(error.where().line, bad.line) << error.what();
    EXPECT_NE(error.message().find(bad.message), std::string::npos) << error.what();
  }
}

// A unit hexahedron in msh 4.1 with `elements` as its $Elements block (from line 24).
std::string msh_with_elements(const std::string& elements) {
  return "\n$MeshFormat\n4.1 0 8\n$EndMeshFormat\n$Nodes\n1 8 1 8\n3 1 0 8\n1\n2\n3\n4\n5\n6\n7\n8\n"
         "0 0 0\n1 0 0\n1 1 0\n0 1 0\n0 0 1\n1 0 1\n1 1 1\n0 1 1\n$EndNodes\n" + elements;
}

TEST(MeshImport, GmshErrorsNameTheLine) {
  expect_bad(hvi::geometry::parse_gmsh_msh, {R"(
$MeshFormat
2.2 0 8
$EndMeshFormat)", 2, "msh version 2.2 is not supported"});
  expect_bad(hvi::geometry::parse_gmsh_msh, {R"(
$MeshFormat
4.1 1 8
$EndMeshFormat)", 2, "binary"});
  expect_bad(hvi::geometry::parse_gmsh_msh, {R"(
solid
)", 1, "not a Gmsh .msh file"});
  const std::string tetra = msh_with_elements("$Elements\n1 1 1 1\n3 1 4 1\n1 1 2 3 5\n$EndElements\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {tetra.c_str(), 26, "element type 4 (4-node tetrahedron) is not supported"});
  const std::string missing = msh_with_elements("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 9\n$EndElements\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {missing.c_str(), 27, "refers to node 9, which is not defined"});
  const std::string inverted = msh_with_elements("$Elements\n1 1 1 1\n3 1 5 1\n1 1 4 3 2 5 8 7 6\n$EndElements\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {inverted.c_str(), 27, "inverted"});
  const std::string number = msh_with_elements("$Elements\n1 1 1 1\n3 1 5 1\n1 1 2 3 4 5 6 7 x\n$EndElements\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {number.c_str(), 27, "expected an integer"});
  const std::string shells = msh_with_elements("$Elements\n1 1 1 1\n2 1 3 1\n1 1 2 3 4\n$EndElements\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {shells.c_str(), 24, "no 8-node hexahedra"});
  const std::string cut = msh_with_elements("$Elements\n1 1 1 1\n3 1 5 1\n");
  expect_bad(hvi::geometry::parse_gmsh_msh, {cut.c_str(), 26, "the file ends inside $Elements"});
}

TEST(MeshImport, LsDynaErrorsNameTheLine) {
  const char* nodes = "*NODE\n"
                      "       1             0.0             0.0             0.0\n"
                      "       2             1.0             0.0             0.0\n"
                      "       3             1.0             1.0             0.0\n"
                      "       4             0.0             1.0             0.0\n"
                      "       5             0.0             0.0             1.0\n"
                      "       6             1.0             0.0             1.0\n"
                      "       7             1.0             1.0             1.0\n"
                      "       8             0.0             1.0             1.0\n";
  const auto deck = [&](const std::string& solid) { return "\n*KEYWORD\n" + std::string(nodes) + "*ELEMENT_SOLID\n" + solid; };
  const std::string missing = deck("       1       1       1       2       3       4       5       6       7      10\n");
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {missing.c_str(), 12, "refers to node 10"});
  const std::string wedge = deck("       1       1       1       2       3       4       5       6       6       6\n");
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {wedge.c_str(), 12, "repeats node 6"});
  const std::string blank = deck("       1       1       1       2       3       4       5       6       7\n");
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {blank.c_str(), 12, "missing node n8"});
  const std::string no_nodes = deck("       1       1\n*END\n");
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {no_nodes.c_str(), 12, "has no node card"});
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {R"(
*KEYWORD
*NODE
       1             0.0            abc             0.0
)", 3, "expected a number for y, got 'abc'"});
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {R"(
*KEYWORD LONG=Y
)", 1, "long (20-column) keyword format"});
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {R"(
*KEYWORD I10=Y
)", 1, "I10 (10-column id) keyword format"});
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {R"(
*KEYWORD
*NODE
       1             0.0             0.0             0.0
       1             1.0             0.0             0.0
*ELEMENT_SOLID
       1       1       1       2       3       4       5       6       7       8
)", 4, "node 1 is defined twice"});
  expect_bad(hvi::geometry::parse_lsdyna_keyword, {R"(
*KEYWORD
*ELEMENT_SHELL
       1       1       1       2       3       4
*END
)", 4, "no *ELEMENT_SOLID hexahedra"});
}

}  // namespace
