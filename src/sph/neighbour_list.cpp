#include "hvi/sph/neighbour_list.hpp"

#include <algorithm>
#include <cmath>
#include <utility>

namespace hvi::sph {

namespace {

// A dense uniform grid over the bounding box of all rows, with particles counting-sorted into its
// cells. Cells are half the pair reach (a stencil of 5 x 5 x 5 cells checks about 40 % fewer
// candidates than 27 cells of the full reach); when the rows are spread so thinly that this grid
// would have far more cells than rows (fragments flying apart), the cells grow instead.
struct CellGrid {
  double origin[3];
  double inv_cell;
  std::int64_t dims[3];
  int stencil;                          // cells to search on each side
  std::vector<std::int32_t> cell_start; // [cells + 1]
  std::vector<std::int32_t> rows;       // rows sorted by cell

  std::int64_t coordinate(double x, int axis) const {
    const auto c = static_cast<std::int64_t>((x - origin[axis]) * inv_cell);
    return std::clamp<std::int64_t>(c, 0, dims[axis] - 1);
  }
  std::int64_t index(std::int64_t i, std::int64_t j, std::int64_t k) const { return i + dims[0] * (j + dims[1] * k); }
};

CellGrid make_grid(std::span<const double> x, std::size_t n, double reach) {
  CellGrid grid;
  double lo[3] = {x[0], x[1], x[2]}, hi[3] = {x[0], x[1], x[2]};
  for (std::size_t i = 1; i < n; ++i)
    for (int c = 0; c < 3; ++c) {
      lo[c] = std::min(lo[c], x[3 * i + c]);
      hi[c] = std::max(hi[c], x[3 * i + c]);
    }
  const double max_cells = 8.0 * static_cast<double>(n) + 4096.0;
  double cell = 0.5 * reach;
  auto count = [&](double size) {
    double cells = 1.0;
    for (int c = 0; c < 3; ++c) cells *= std::floor((hi[c] - lo[c]) / size) + 1.0;
    return cells;
  };
  while (count(cell) > max_cells) cell *= 1.5;
  grid.inv_cell = 1.0 / cell;
  grid.stencil = static_cast<int>(std::ceil(reach / cell - 1e-12));
  for (int c = 0; c < 3; ++c) {
    grid.origin[c] = lo[c];
    grid.dims[c] = static_cast<std::int64_t>(std::floor((hi[c] - lo[c]) * grid.inv_cell)) + 1;
  }
  const std::int64_t cells = grid.dims[0] * grid.dims[1] * grid.dims[2];
  std::vector<std::int32_t> cell_of(n);
  grid.cell_start.assign(static_cast<std::size_t>(cells) + 1, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const std::int64_t c = grid.index(grid.coordinate(x[3 * i], 0), grid.coordinate(x[3 * i + 1], 1),
                                      grid.coordinate(x[3 * i + 2], 2));
    cell_of[i] = static_cast<std::int32_t>(c);
    ++grid.cell_start[c + 1];
  }
  for (std::int64_t c = 0; c < cells; ++c) grid.cell_start[c + 1] += grid.cell_start[c];
  grid.rows.resize(n);
  std::vector<std::int32_t> next(grid.cell_start.begin(), grid.cell_start.end() - 1);
  for (std::size_t i = 0; i < n; ++i) grid.rows[next[cell_of[i]]++] = static_cast<std::int32_t>(i);
  return grid;
}

}  // namespace

void build_neighbour_list(std::span<const double> x, std::span<const double> h, std::span<const std::uint64_t> key,
                          std::size_t n_owned, double support, double skin, NeighbourList& list) {
  const std::size_t n_total = h.size();
  const auto key_of = [&](std::size_t row) { return key.empty() ? std::uint64_t{row} : key[row]; };
  list.support = support;
  list.skin = skin;
  list.offsets.assign(n_total + 1, 0);
  list.neighbours.clear();
  list.visit.resize(n_total);
  for (std::size_t a = 0; a < n_total; ++a) list.visit[a] = static_cast<std::int32_t>(a);
  if (!key.empty())
    std::sort(list.visit.begin(), list.visit.end(), [&](std::int32_t a, std::int32_t b) { return key[a] < key[b]; });
  if (n_owned == 0) return;

  const double h_max = *std::max_element(h.begin(), h.end());
  const CellGrid grid = make_grid(x, n_total, support * h_max + skin);
  const int s = grid.stencil;
  list.neighbours.reserve(n_owned * 40);
  std::vector<std::pair<std::uint64_t, std::int32_t>> found;  // (key, row) of one row's pairs
  for (std::size_t a = 0; a < n_total; ++a) {
    // A ghost row lists its pairs with owned rows only: ghost-ghost pairs are another rank's.
    const bool owned = a < n_owned;
    const std::uint64_t key_a = key_of(a);
    const double* xa = &x[3 * a];
    const double ha = h[a];
    const std::int64_t ci = grid.coordinate(xa[0], 0), cj = grid.coordinate(xa[1], 1), ck = grid.coordinate(xa[2], 2);
    found.clear();
    for (std::int64_t k = std::max<std::int64_t>(ck - s, 0); k <= std::min(ck + s, grid.dims[2] - 1); ++k)
      for (std::int64_t j = std::max<std::int64_t>(cj - s, 0); j <= std::min(cj + s, grid.dims[1] - 1); ++j) {
        // The cells of one row of the stencil are contiguous in `rows`.
        const std::int64_t first = grid.index(std::max<std::int64_t>(ci - s, 0), j, k);
        const std::int64_t last = grid.index(std::min(ci + s, grid.dims[0] - 1), j, k);
        for (std::int32_t r = grid.cell_start[first]; r < grid.cell_start[last + 1]; ++r) {
          const std::int32_t b = grid.rows[r];
          if (!owned && static_cast<std::size_t>(b) >= n_owned) continue;
          const std::uint64_t key_b = key_of(static_cast<std::size_t>(b));
          if (key_b <= key_a) continue;
          const double* xb = &x[3 * b];
          const double dx = xa[0] - xb[0], dy = xa[1] - xb[1], dz = xa[2] - xb[2];
          const double reach = 0.5 * support * (ha + h[b]) + skin;
          if (dx * dx + dy * dy + dz * dz < reach * reach) found.emplace_back(key_b, b);
        }
      }
    std::sort(found.begin(), found.end());
    for (const auto& entry : found) list.neighbours.push_back(entry.second);
    list.offsets[a + 1] = static_cast<std::int32_t>(list.neighbours.size());
  }
}

void keep_pairs_within_groups(std::span<const std::int32_t> group, NeighbourList& list) {
  std::size_t kept = 0;
  std::int32_t begin = 0;
  for (std::size_t a = 0; a + 1 < list.offsets.size(); ++a) {
    const std::int32_t end = list.offsets[a + 1];
    for (std::int32_t k = begin; k < end; ++k)
      if (group[list.neighbours[k]] == group[a]) list.neighbours[kept++] = list.neighbours[k];
    begin = end;
    list.offsets[a + 1] = static_cast<std::int32_t>(kept);
  }
  list.neighbours.resize(kept);
}

void route_pairs(std::span<const std::int32_t> group, std::span<const PairRoute> route, int groups,
                 NeighbourList& list, NeighbourList& moved) {
  moved.support = list.support;
  moved.skin = list.skin;
  moved.visit = list.visit;
  moved.offsets.assign(list.offsets.size(), 0);
  moved.neighbours.clear();
  std::size_t kept = 0;
  std::int32_t begin = 0;
  for (std::size_t a = 0; a + 1 < list.offsets.size(); ++a) {
    const std::int32_t end = list.offsets[a + 1];
    for (std::int32_t k = begin; k < end; ++k) {
      const std::int32_t b = list.neighbours[k];
      switch (route[static_cast<std::size_t>(group[a]) * groups + group[b]]) {
        case PairRoute::Keep:
          list.neighbours[kept++] = b;
          break;
        case PairRoute::Move:
          moved.neighbours.push_back(b);
          break;
        case PairRoute::Drop:
          break;
      }
    }
    begin = end;
    list.offsets[a + 1] = static_cast<std::int32_t>(kept);
    moved.offsets[a + 1] = static_cast<std::int32_t>(moved.neighbours.size());
  }
  list.neighbours.resize(kept);
}

}  // namespace hvi::sph
