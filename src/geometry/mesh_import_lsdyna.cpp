// LS-DYNA keyword reader for *NODE and *ELEMENT_SOLID (hex_mesh_import.hpp). Cards are either
// fixed-width (the LS-DYNA manual's standard format: *NODE nid I8, x y z E16; *ELEMENT_SOLID eid pid
// n1..n8 I8) or comma-separated free format; '$' starts a comment line.
#include <algorithm>
#include <cctype>
#include <string>

#include "hvi/geometry/hex_mesh_import.hpp"
#include "mesh_import_text.hpp"

namespace hvi::geometry {

namespace {

enum class Block { Other, Node, Solid };

std::string upper(std::string_view s) {
  std::string out(s);
  std::transform(out.begin(), out.end(), out.begin(), [](unsigned char c) { return std::toupper(c); });
  return out;
}

std::string_view field_or_blank(const std::vector<detail::CardField>& fields, std::size_t i) {
  return i < fields.size() ? fields[i].text : std::string_view{};
}

class KeywordReader {
 public:
  KeywordReader(const std::string& text, const std::string& file) : text_(text, file) {}

  HexMesh read() {
    Block block = Block::Other;
    while (text_.next_line()) {
      const std::string_view line = text_.line();
      if (line.empty() || line[0] == '$') continue;
      if (line[0] == '*') {
        if (pending_) text_.fail_at(pending_->line, "element " + std::to_string(pending_->id) + " has no node card");
        block = keyword(line);
        if (upper(detail::trim(line)) == "*END") break;
        continue;
      }
      if (block == Block::Node) read_node(line);
      if (block == Block::Solid) read_solid(line);
    }
    if (pending_) text_.fail_at(pending_->line, "element " + std::to_string(pending_->id) + " has no node card");
    if (raw_.element_nodes.empty()) text_.fail("no *ELEMENT_SOLID hexahedra in the file");
    return detail::assemble_imported_mesh(raw_, text_);
  }

 private:
  Block keyword(std::string_view line) {
    const std::string card = upper(detail::trim(line));
    const auto words = detail::split_words(card);
    const std::string name(words[0]);
    if (name.back() == '+' || name.back() == '%' || (words.size() > 1 && (words[1] == "+" || words[1] == "%")) ||
        (name == "*KEYWORD" && card.find("LONG=Y") != std::string::npos))
      text_.fail("the long (20-column) keyword format is not supported: write the mesh in the standard format");
    if (name == "*KEYWORD" && card.find("I10=Y") != std::string::npos)
      text_.fail("the I10 (10-column id) keyword format is not supported: write the mesh in the standard format");
    if (name.rfind("*INCLUDE", 0) == 0) text_.fail(name + " is not supported: give the whole mesh in one file");
    if (name == "*NODE") return Block::Node;
    if (name == "*ELEMENT_SOLID") return Block::Solid;
    if (name.rfind("*ELEMENT_SOLID", 0) == 0)
      text_.fail(name + " is not supported: only *ELEMENT_SOLID with 8-node hexahedra");
    return Block::Other;
  }

  std::int64_t integer(std::string_view field, const std::string& what) {
    const auto value = detail::to_integer(field);
    if (field.empty()) text_.fail("missing " + what);
    if (!value) text_.fail("expected an integer for " + what + ", got '" + std::string(field) + "'");
    return *value;
  }

  void read_node(std::string_view line) {
    const auto fields = detail::split_card(line, {8, 16, 16, 16, 8, 8});
    raw_.node_id.push_back(integer(field_or_blank(fields, 0), "the node id (columns 1-8)"));
    raw_.node_line.push_back(text_.line_number());
    Vec3 x{0, 0, 0};  // blank coordinates are 0, as in LS-DYNA
    for (int d = 0; d < 3; ++d) {
      const std::string_view field = field_or_blank(fields, 1 + d);
      if (field.empty()) continue;
      const auto value = detail::to_double(field);
      if (!value) text_.fail(std::string("expected a number for ") + "xyz"[d] + ", got '" + std::string(field) + "'");
      x[d] = *value;
    }
    raw_.node.push_back(x);
  }

  struct Pending {
    std::int64_t id = 0;
    int line = 0;
  };

  // One card "eid pid n1..n8", or "eid pid" followed by a card "n1..n8 [n9 n10]".
  void read_solid(std::string_view line) {
    const auto fields = detail::split_card(line, {8});
    if (pending_) {
      const Pending element = *pending_;
      pending_.reset();
      add_solid(element, fields, 0);
      return;
    }
    const Pending element{integer(field_or_blank(fields, 0), "the element id (columns 1-8)"), text_.line_number()};
    integer(field_or_blank(fields, 1), "the part id (columns 9-16)");
    const bool nodes_follow = std::all_of(fields.begin() + std::min<std::size_t>(2, fields.size()), fields.end(),
                                          [](const detail::CardField& f) { return f.text.empty(); });
    if (nodes_follow) pending_ = element;
    else add_solid(element, fields, 2);
  }

  void add_solid(const Pending& element, const std::vector<detail::CardField>& fields, std::size_t first_node) {
    std::array<std::int64_t, 8> nodes;
    for (std::size_t c = 0; c < 8; ++c)
      nodes[c] = integer(field_or_blank(fields, first_node + c), "node n" + std::to_string(c + 1));
    for (std::size_t i = first_node + 8; i < fields.size(); ++i)
      if (!fields[i].text.empty() && detail::to_integer(fields[i].text) != 0)
        text_.fail("more than 8 nodes: only 8-node hexahedra are supported");
    raw_.element_id.push_back(element.id);
    raw_.element_nodes.push_back(nodes);
    raw_.element_line.push_back(element.line);
  }

  detail::MeshText text_;
  detail::RawMesh raw_;
  std::optional<Pending> pending_;  // an element whose node card comes next
};

}  // namespace

HexMesh parse_lsdyna_keyword(const std::string& text, const std::string& file) {
  return KeywordReader(text, file).read();
}

}  // namespace hvi::geometry
