// Gmsh .msh 4.1 ASCII reader (hex_mesh_import.hpp). Layout (Gmsh reference manual, "MSH file
// format"): $Nodes holds entity blocks "dim tag parametric count", then `count` node tags, then
// `count` coordinate lines; $Elements holds blocks "dim tag type count", then `count` lines
// "element-tag node-tags...".
#include <map>
#include <string>

#include "hvi/geometry/hex_mesh_import.hpp"
#include "mesh_import_text.hpp"

namespace hvi::geometry {

namespace {

constexpr int kHexahedron8 = 5;

// Names of the element types a 3D Gmsh mesh commonly holds, for messages.
const std::map<std::int64_t, const char*> kElementTypeNames = {
    {4, "4-node tetrahedron"}, {6, "6-node prism"},        {7, "5-node pyramid"},
    {11, "10-node tetrahedron"}, {12, "27-node hexahedron"}, {17, "20-node hexahedron"}};

class GmshReader {
 public:
  GmshReader(const std::string& text, const std::string& file) : text_(text, file) {}

  HexMesh read() {
    if (!next() || text_.line() != "$MeshFormat") text_.fail("not a Gmsh .msh file: expected $MeshFormat on line 1");
    read_format();
    int elements_line = 0;
    while (next()) {
      const std::string section(detail::trim(text_.line()));
      if (section == "$Nodes") {
        read_nodes();
      } else if (section == "$Elements") {
        elements_line = text_.line_number();
        read_elements();
      } else if (section.size() > 1 && section[0] == '$') {
        skip_section(section.substr(1));
      } else if (!section.empty()) {
        text_.fail("expected a section such as $Nodes or $Elements, got '" + section + "'");
      }
    }
    if (raw_.element_nodes.empty())
      text_.fail_at(elements_line > 0 ? elements_line : text_.line_number(),
                    elements_line > 0 ? "no 8-node hexahedra (element type 5) in $Elements" : "no $Elements section");
    return detail::assemble_imported_mesh(raw_, text_);
  }

 private:
  bool next() { return text_.next_line(); }
  void need_line(const char* inside) {
    if (!next()) text_.fail(std::string("the file ends inside ") + inside);
  }

  std::vector<std::int64_t> integers(std::size_t count, const char* what) {
    const auto words = detail::split_words(text_.line());
    if (words.size() < count)
      text_.fail(std::string("expected ") + std::to_string(count) + " numbers (" + what + "), got " +
                 std::to_string(words.size()));
    std::vector<std::int64_t> values;
    for (std::size_t i = 0; i < count; ++i) {
      const auto value = detail::to_integer(words[i]);
      if (!value) text_.fail(std::string("expected an integer (") + what + "), got '" + std::string(words[i]) + "'");
      values.push_back(*value);
    }
    return values;
  }

  void read_format() {
    need_line("$MeshFormat");
    const auto words = detail::split_words(text_.line());
    if (words.size() < 3) text_.fail("expected 'version file-type data-size' in $MeshFormat");
    if (words[1] != "0") text_.fail("binary .msh files are not supported: save the mesh as ASCII");
    if (words[0] != "4.1")
      text_.fail("msh version " + std::string(words[0]) +
                 " is not supported: save the mesh as version 4.1 ASCII (gmsh -format msh41)");
    need_line("$MeshFormat");
    if (detail::trim(text_.line()) != "$EndMeshFormat") text_.fail("expected $EndMeshFormat");
  }

  void skip_section(const std::string& name) {
    const std::string end = "$End" + name;
    const int start = text_.line_number();
    while (next())
      if (detail::trim(text_.line()) == end) return;
    text_.fail_at(start, "section $" + name + " has no " + end);
  }

  void read_nodes() {
    need_line("$Nodes");
    const auto header = integers(4, "entity blocks, nodes, smallest and largest node tag");
    for (std::int64_t block = 0; block < header[0]; ++block) {
      need_line("$Nodes");
      const auto entity = integers(4, "entity dimension, entity tag, parametric, nodes in block");
      const std::int64_t count = entity[3];
      for (std::int64_t i = 0; i < count; ++i) {
        need_line("$Nodes");
        raw_.node_id.push_back(integers(1, "node tag")[0]);
        raw_.node_line.push_back(text_.line_number());
      }
      for (std::int64_t i = 0; i < count; ++i) {
        need_line("$Nodes");
        const auto words = detail::split_words(text_.line());
        if (words.size() < 3) text_.fail("expected the x y z coordinates of a node");
        Vec3 x;
        for (int d = 0; d < 3; ++d) {
          const auto value = detail::to_double(words[d]);
          if (!value) text_.fail("expected a coordinate, got '" + std::string(words[d]) + "'");
          x[d] = *value;
        }
        raw_.node.push_back(x);
      }
    }
    need_line("$Nodes");
    if (detail::trim(text_.line()) != "$EndNodes")
      text_.fail("expected $EndNodes after " + std::to_string(header[1]) + " nodes");
  }

  void read_elements() {
    need_line("$Elements");
    const auto header = integers(4, "entity blocks, elements, smallest and largest element tag");
    for (std::int64_t block = 0; block < header[0]; ++block) {
      need_line("$Elements");
      const auto entity = integers(4, "entity dimension, entity tag, element type, elements in block");
      const std::int64_t dimension = entity[0], type = entity[2], count = entity[3];
      const auto known = kElementTypeNames.find(type);
      if (dimension == 3 && type != kHexahedron8)
        text_.fail("element type " + std::to_string(type) + " (" +
                   (known != kElementTypeNames.end() ? known->second : "unknown") +
                   ") is not supported: only 8-node hexahedra (type 5)");
      for (std::int64_t i = 0; i < count; ++i) {
        need_line("$Elements");
        if (type != kHexahedron8) continue;  // points, lines and surfaces: not part of the solid
        const auto values = integers(9, "element tag and 8 node tags");
        raw_.element_id.push_back(values[0]);
        raw_.element_nodes.push_back({values[1], values[2], values[3], values[4], values[5], values[6], values[7], values[8]});
        raw_.element_line.push_back(text_.line_number());
      }
    }
    need_line("$Elements");
    if (detail::trim(text_.line()) != "$EndElements")
      text_.fail("expected $EndElements after " + std::to_string(header[1]) + " elements");
  }

  detail::MeshText text_;
  detail::RawMesh raw_;
};

}  // namespace

HexMesh parse_gmsh_msh(const std::string& text, const std::string& file) { return GmshReader(text, file).read(); }

}  // namespace hvi::geometry
