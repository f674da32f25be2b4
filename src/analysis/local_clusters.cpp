#include "local_clusters.hpp"

#include <algorithm>

#include "hvi/analysis/union_find.hpp"

namespace hvi::analysis::detail {

Components connected_components(const CellIndex& index, std::span<const std::uint8_t> active) {
  const std::size_t cells = index.cells(), points = index.points();
  const auto& start = index.start;
  auto is_active = [&](std::int32_t s) { return active.empty() || active[s] != 0; };

  // Inside each cell first, while every point is still a set of its own: each successful union
  // leaves one set fewer, and a cell whose active points have become one set stops early (dense
  // cells cost about one test per point instead of one per pair). Such a joined cell is one node
  // of the graph between cells; in the few other cells, each set of points is a node.
  std::vector<std::int32_t> node(points, -1);  // per active point
  std::vector<std::uint8_t> joined(cells, 0), occupied(cells, 0);
  std::int32_t nodes = static_cast<std::int32_t>(cells);
  {
    UnionFind within(points);
    for (std::size_t c = 0; c < cells; ++c) {
      std::int32_t sets_left = 0;
      for (std::int32_t i = start[c]; i < start[c + 1]; ++i) sets_left += is_active(i);
      occupied[c] = sets_left > 0;
      for (std::int32_t i = start[c]; i < start[c + 1] && sets_left > 1; ++i) {
        if (!is_active(i)) continue;
        for (std::int32_t j = i + 1; j < start[c + 1]; ++j)
          if (is_active(j) && index.close(i, j) && within.unite(i, j) && --sets_left == 1) break;
      }
      joined[c] = sets_left == 1;
      for (std::int32_t i = start[c]; i < start[c + 1]; ++i)
        if (is_active(i) && (joined[c] || within.find(i) == i)) node[i] = joined[c] ? static_cast<std::int32_t>(c) : nodes++;
      if (!joined[c])
        for (std::int32_t i = start[c]; i < start[c + 1]; ++i)
          if (is_active(i)) node[i] = node[within.find(i)];
    }
  }

  // Between neighbouring cells, on nodes: two joined cells need one close pair to merge and no test
  // at all when they are one set already, which in the interior of a fragment is all there is to
  // do. Against a joined cell, a point of another cell is tested only if it is not in its set yet,
  // and only until its first close point.
  UnionFind sets(static_cast<std::size_t>(nodes));
  auto join_first_close_pair = [&](std::size_t a, std::size_t b) {
    for (std::int32_t i = start[a]; i < start[a + 1]; ++i) {
      if (!is_active(i)) continue;
      for (std::int32_t j = start[b]; j < start[b + 1]; ++j)
        if (is_active(j) && index.close(i, j)) {
          sets.unite(node[i], node[j]);
          return;
        }
    }
  };
  auto join_to_cell = [&](std::size_t cell, std::size_t other) {
    for (std::int32_t j = start[other]; j < start[other + 1]; ++j) {
      if (!is_active(j) || sets.find(node[j]) == sets.find(static_cast<std::int32_t>(cell))) continue;
      for (std::int32_t i = start[cell]; i < start[cell + 1]; ++i)
        if (is_active(i) && index.close(i, j)) {
          sets.unite(static_cast<std::int32_t>(cell), node[j]);
          break;
        }
    }
  };
  for_each_neighbour_cell_pair(index, [&](std::size_t a, std::size_t b) {
    if (!occupied[a] || !occupied[b]) return;
    if (joined[a] && joined[b]) {
      if (sets.find(static_cast<std::int32_t>(a)) != sets.find(static_cast<std::int32_t>(b))) join_first_close_pair(a, b);
    } else if (joined[a] || joined[b]) {
      joined[a] ? join_to_cell(a, b) : join_to_cell(b, a);
    } else {
      for (std::int32_t i = start[a]; i < start[a + 1]; ++i) {
        if (!is_active(i)) continue;
        for (std::int32_t j = start[b]; j < start[b + 1]; ++j)
          if (is_active(j) && index.close(i, j)) sets.unite(node[i], node[j]);
      }
    }
  });

  // Components numbered densely in sorted order.
  Components result;
  result.of_point.assign(points, -1);
  std::vector<std::int32_t> component_of_root(static_cast<std::size_t>(nodes), -1);
  for (std::size_t s = 0; s < points; ++s) {
    if (node[s] < 0) continue;
    std::int32_t& c = component_of_root[sets.find(node[s])];
    if (c < 0) c = static_cast<std::int32_t>(result.count++);
    result.of_point[s] = c;
  }
  return result;
}

std::vector<std::int32_t> count_neighbours(const CellIndex& index, std::size_t n_owned, std::int32_t saturation) {
  const std::size_t points = index.points(), cells = index.cells();
  const auto& start = index.start;
  std::vector<std::int32_t> count(points, 1);
  std::vector<std::int32_t> open(cells, 0);  // points of the cell still below saturation
  for (std::size_t c = 0; c < cells; ++c)
    for (std::int32_t s = start[c]; s < start[c + 1]; ++s) {
      if (static_cast<std::size_t>(index.row[s]) >= n_owned || count[s] >= saturation)
        count[s] = std::max(count[s], saturation);
      else
        ++open[c];
    }
  auto count_pair = [&](std::int32_t s, std::size_t cs, std::int32_t t, std::size_t ct) {
    if ((count[s] >= saturation && count[t] >= saturation) || !index.close(s, t)) return;
    if (count[s] < saturation && ++count[s] == saturation) --open[cs];
    if (count[t] < saturation && ++count[t] == saturation) --open[ct];
  };
  for (std::size_t c = 0; c < cells; ++c) {
    if (open[c] == 0) continue;
    for (std::int32_t s = start[c]; s < start[c + 1]; ++s)
      for (std::int32_t t = s + 1; t < start[c + 1]; ++t) count_pair(s, c, t, c);
  }
  for_each_neighbour_cell_pair(index, [&](std::size_t a, std::size_t b) {
    if (open[a] == 0 && open[b] == 0) return;
    for (std::int32_t s = start[a]; s < start[a + 1]; ++s)
      for (std::int32_t t = start[b]; t < start[b + 1]; ++t) count_pair(s, a, t, b);
  });
  return count;
}

std::vector<std::int32_t> border_components(const CellIndex& index, std::size_t n_owned,
                                            std::span<const std::int32_t> component,
                                            std::span<const std::uint64_t> label) {
  const std::size_t points = index.points(), cells = index.cells();
  const auto& start = index.start;
  auto is_candidate = [&](std::int32_t s) {
    return component[s] < 0 && static_cast<std::size_t>(index.row[s]) < n_owned;
  };
  // Cells without candidates next to cells without core points (all of a fragment's interior, and
  // the noise far from it) are skipped.
  std::vector<std::uint8_t> has_core(cells, 0), has_candidate(cells, 0);
  for (std::size_t c = 0; c < cells; ++c)
    for (std::int32_t s = start[c]; s < start[c + 1]; ++s) {
      has_core[c] |= component[s] >= 0;
      has_candidate[c] |= is_candidate(s);
    }
  std::vector<std::int32_t> best(points, -1);
  auto consider = [&](std::int32_t candidate, std::int32_t core) {
    const std::int32_t c = component[core];
    if (index.close(candidate, core) && (best[candidate] < 0 || label[c] < label[best[candidate]])) best[candidate] = c;
  };
  auto visit = [&](std::size_t a, std::size_t b) {
    if (!(has_candidate[a] && has_core[b]) && !(has_candidate[b] && has_core[a])) return;
    for (std::int32_t s = start[a]; s < start[a + 1]; ++s)
      for (std::int32_t t = (a == b ? s + 1 : start[b]); t < start[b + 1]; ++t) {
        if (is_candidate(s) && component[t] >= 0)
          consider(s, t);
        else if (is_candidate(t) && component[s] >= 0)
          consider(t, s);
      }
  };
  for (std::size_t c = 0; c < cells; ++c) visit(c, c);
  for_each_neighbour_cell_pair(index, visit);
  return best;
}

}  // namespace hvi::analysis::detail
