// Mesh file reading helpers (mesh_import_text.hpp).
#include "mesh_import_text.hpp"

#include <algorithm>
#include <charconv>
#include <unordered_map>

namespace hvi::geometry::detail {

MeshText::MeshText(const std::string& text, std::string file) : text_(text), file_(std::move(file)) {}

bool MeshText::next_line() {
  if (next_ >= text_.size()) return false;
  std::size_t end = text_.find('\n', next_);
  if (end == std::string_view::npos) end = text_.size();
  line_ = text_.substr(next_, end - next_);
  if (!line_.empty() && line_.back() == '\r') line_.remove_suffix(1);
  next_ = end + 1;
  ++line_number_;
  return true;
}

void MeshText::fail(const std::string& message) const { fail_at(line_number_, message); }

void MeshText::fail_at(int line, const std::string& message) const {
  throw InputError({file_, line, 0}, "", message);
}

std::string_view trim(std::string_view s) {
  const std::size_t first = s.find_first_not_of(" \t");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t") - first + 1);
}

std::vector<std::string_view> split_words(std::string_view line) {
  std::vector<std::string_view> words;
  std::size_t i = 0;
  while (true) {
    i = line.find_first_not_of(" \t", i);
    if (i == std::string_view::npos) return words;
    const std::size_t end = std::min(line.find_first_of(" \t", i), line.size());
    words.push_back(line.substr(i, end - i));
    i = end;
  }
}

std::vector<std::string_view> split_commas(std::string_view line) {
  std::vector<std::string_view> fields;
  std::size_t start = 0;
  while (true) {
    const std::size_t comma = line.find(',', start);
    fields.push_back(trim(line.substr(start, comma == std::string_view::npos ? std::string_view::npos : comma - start)));
    if (comma == std::string_view::npos) return fields;
    start = comma + 1;
  }
}

std::vector<CardField> split_card(std::string_view card, const std::vector<int>& widths, std::size_t at_least) {
  std::vector<CardField> fields;
  if (card.find(',') != std::string_view::npos) {
    std::size_t start = 0;
    while (true) {
      const std::size_t comma = card.find(',', start);
      const std::size_t length = comma == std::string_view::npos ? std::string_view::npos : comma - start;
      fields.push_back({trim(card.substr(start, length)), static_cast<int>(start) + 1});
      if (comma == std::string_view::npos) break;
      start = comma + 1;
    }
    while (fields.size() < at_least) fields.push_back({});
    return fields;
  }
  std::size_t start = 0;
  for (std::size_t i = 0; start < card.size() || i < at_least; ++i) {
    const auto width = static_cast<std::size_t>(widths[std::min(i, widths.size() - 1)]);
    fields.push_back({start < card.size() ? trim(card.substr(start, width)) : std::string_view{},
                      static_cast<int>(start) + 1});
    start += width;
  }
  return fields;
}

std::optional<double> to_double(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  double value = 0.0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

std::optional<std::int64_t> to_integer(std::string_view token) {
  if (!token.empty() && token.front() == '+') token.remove_prefix(1);
  std::int64_t value = 0;
  const auto [end, error] = std::from_chars(token.data(), token.data() + token.size(), value);
  if (token.empty() || error != std::errc() || end != token.data() + token.size()) return std::nullopt;
  return value;
}

HexMesh assemble_imported_mesh(const RawMesh& raw, const MeshText& text) {
  std::unordered_map<std::int64_t, std::size_t> row_of_id;
  for (std::size_t i = 0; i < raw.node_id.size(); ++i)
    if (!row_of_id.emplace(raw.node_id[i], i).second)
      text.fail_at(raw.node_line[i], "node " + std::to_string(raw.node_id[i]) + " is defined twice");

  constexpr NodeIndex kUnused = -1;
  std::vector<NodeIndex> index_of_row(raw.node_id.size(), kUnused);
  HexMesh mesh;
  mesh.element.resize(raw.element_nodes.size());
  mesh.file_element_id = raw.element_id;
  // Elements first collect node rows; the used rows get their indices in file order afterwards.
  for (std::size_t e = 0; e < raw.element_nodes.size(); ++e) {
    const auto& ids = raw.element_nodes[e];
    for (int c = 0; c < 8; ++c) {
      const auto found = row_of_id.find(ids[c]);
      if (found == row_of_id.end())
        text.fail_at(raw.element_line[e], "element " + std::to_string(raw.element_id[e]) + " refers to node " +
                                              std::to_string(ids[c]) + ", which is not defined");
      if (std::count(ids.begin(), ids.end(), ids[c]) > 1)
        text.fail_at(raw.element_line[e],
                     "element " + std::to_string(raw.element_id[e]) + " repeats node " + std::to_string(ids[c]) +
                         " (a degenerate wedge or tetrahedron); only 8-node hexahedra are supported");
      mesh.element[e][c] = static_cast<NodeIndex>(found->second);
      index_of_row[found->second] = 0;
    }
  }
  for (std::size_t row = 0; row < raw.node_id.size(); ++row)
    if (index_of_row[row] != kUnused) {
      index_of_row[row] = static_cast<NodeIndex>(mesh.node.size());
      mesh.node.push_back(raw.node[row]);
      mesh.file_node_id.push_back(raw.node_id[row]);
    }
  for (std::size_t e = 0; e < mesh.element.size(); ++e) {
    for (NodeIndex& n : mesh.element[e]) n = index_of_row[static_cast<std::size_t>(n)];
    const auto jacobians = corner_jacobians(mesh, e);
    if (*std::min_element(jacobians.begin(), jacobians.end()) <= 0.0)
      text.fail_at(raw.element_line[e], "element " + std::to_string(raw.element_id[e]) +
                                            " is inverted or degenerate (a corner Jacobian <= 0): nodes 1-4 "
                                            "must run counter-clockwise seen from nodes 5-8");
  }
  return mesh;
}

}  // namespace hvi::geometry::detail
