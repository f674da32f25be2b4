#include "cell_index.hpp"

#include <algorithm>
#include <bit>
#include <cmath>
#include <memory>
#include <stdexcept>
#include <utility>

namespace hvi::analysis::detail {

namespace {

// What is sorted: a point's cell key and its row. Packed into one word (key above the row bits)
// when both fit, which halves the memory traffic of the sort; a pair of words otherwise.
struct KeyAndRow {
  std::uint64_t key;
  std::int32_t row;
};

// LSD radix sort on bits [first_bit, first_bit + bits) of key_of(item), 11 bits per pass (the
// counts fit in L1), all digits counted in one pass: linear in the number of points.
template <class Item, class KeyOf>
std::unique_ptr<Item[]> radix_sort(std::unique_ptr<Item[]> items, std::size_t n, int first_bit, int bits,
                                   KeyOf key_of) {
  constexpr int kDigit = 11;
  constexpr std::size_t kBuckets = std::size_t{1} << kDigit;
  const int passes = (bits + kDigit - 1) / kDigit;
  auto digit = [&](const Item& item, int pass) { return (key_of(item) >> (first_bit + pass * kDigit)) & (kBuckets - 1); };
  std::vector<std::size_t> offset(static_cast<std::size_t>(passes) * kBuckets, 0);
  for (std::size_t i = 0; i < n; ++i)
    for (int p = 0; p < passes; ++p) ++offset[p * kBuckets + digit(items[i], p)];
  auto buffer = std::make_unique_for_overwrite<Item[]>(n);
  for (int p = 0; p < passes; ++p) {
    std::size_t* at = &offset[p * kBuckets];
    std::size_t sum = 0;
    for (std::size_t b = 0; b < kBuckets; ++b) sum += std::exchange(at[b], sum);
    for (std::size_t i = 0; i < n; ++i) buffer[at[digit(items[i], p)]++] = items[i];
    items.swap(buffer);
  }
  return items;
}

// The cell grid: origin, cell edge and the bit layout of the keys.
struct Grid {
  double lo[3];
  double inv_cell;
  std::uint64_t max_cell[3];
  int bits[3];
  int key_bits() const { return bits[0] + bits[1] + bits[2]; }
};

Grid make_grid(const double lo[3], const double hi[3], double eps) {
  // Cells a little larger than eps: the rounding of (x - lo) / cell (relative 2^-52, so below 2^-21
  // cells while coordinates stay below 2^30 cells) cannot then put two points closer than eps two
  // cells apart. A cloud so sparse that it spans more cells, or that its cell coordinates need more
  // than 64 bits, gets larger cells (more candidate pairs, same result).
  Grid grid;
  double cell = eps * (1.0 + 1e-6);
  for (;;) {
    bool fits = true;
    for (int k = 0; k < 3; ++k) {
      const double span = std::floor((hi[k] - lo[k]) * (1.0 / cell));
      fits = fits && span < 0x1p30;
      grid.max_cell[k] = fits ? static_cast<std::uint64_t>(span) : 0;
      grid.bits[k] = std::bit_width(grid.max_cell[k] + 1);  // one spare value for the neighbour x + 1, y + 1
    }
    if (fits && grid.key_bits() <= 64) break;
    cell *= 2.0;
  }
  for (int k = 0; k < 3; ++k) grid.lo[k] = lo[k];
  grid.inv_cell = 1.0 / cell;
  return grid;
}

// Sorts the points by cell and fills the index. `item(key, row)` makes the Item to sort;
// `key_of`, `row_of` take it apart again.
template <class Item, class Make, class KeyOf, class RowOf>
void sort_into_cells(std::span<const double> position, std::span<const std::uint8_t> skip, const Grid& grid,
                     int first_key_bit, Make item, KeyOf key_of, RowOf row_of, CellIndex& index) {
  const std::size_t m = index.points(), rows = position.size() / 3;
  auto items = std::make_unique_for_overwrite<Item[]>(m);
  for (std::size_t r = 0, i = 0; r < rows; ++r) {
    if (!skip.empty() && skip[r]) continue;
    std::uint64_t c[3];
    for (int k = 0; k < 3; ++k)
      c[k] = std::min(grid.max_cell[k],
                      static_cast<std::uint64_t>(std::floor((position[3 * r + k] - grid.lo[k]) * grid.inv_cell)));
    items[i++] = item(c[0] | c[1] << index.y_shift | c[2] << index.z_shift, static_cast<std::int32_t>(r));
  }
  items = radix_sort(std::move(items), m, first_key_bit, grid.key_bits(), key_of);

  std::int32_t* row = index.row.get();
  double *x = index.x.get(), *y = index.y.get(), *z = index.z.get();
  std::size_t cells = 0;
  for (std::size_t s = 0; s < m; ++s) {
    const std::size_t r = static_cast<std::size_t>(row_of(items[s]));
    row[s] = static_cast<std::int32_t>(r);
    x[s] = position[3 * r];
    y[s] = position[3 * r + 1];
    z[s] = position[3 * r + 2];
    cells += s == 0 || key_of(items[s]) >> first_key_bit != key_of(items[s - 1]) >> first_key_bit;
  }
  index.key.resize(cells);
  index.start.resize(cells + 1);
  for (std::size_t s = 0, c = 0; s < m; ++s) {
    const std::uint64_t key = key_of(items[s]) >> first_key_bit;
    if (s == 0 || key != key_of(items[s - 1]) >> first_key_bit) {
      index.key[c] = key;
      index.start[c++] = static_cast<std::int32_t>(s);
    }
  }
  index.start[cells] = static_cast<std::int32_t>(m);
}

}  // namespace

CellIndex build_cell_index(std::span<const double> position, std::span<const std::uint8_t> skip, double eps) {
  if (!(eps > 0.0) || !std::isfinite(eps)) throw std::invalid_argument("build_cell_index: eps must be positive");
  CellIndex index;
  index.eps2 = eps * eps;
  const std::size_t rows = position.size() / 3;
  std::size_t m = 0;
  double lo[3] = {0, 0, 0}, hi[3] = {0, 0, 0};
  for (std::size_t r = 0; r < rows; ++r) {
    if (!skip.empty() && skip[r]) continue;
    for (int k = 0; k < 3; ++k) {
      const double v = position[3 * r + k];
      lo[k] = m == 0 ? v : std::min(lo[k], v);
      hi[k] = m == 0 ? v : std::max(hi[k], v);
    }
    ++m;
  }
  if (m == 0) {
    index.start.assign(1, 0);
    return index;
  }
  const Grid grid = make_grid(lo, hi, eps);
  index.y_shift = grid.bits[0];
  index.z_shift = grid.bits[0] + grid.bits[1];
  index.x_mask = (std::uint64_t{1} << grid.bits[0]) - 1;
  index.y_mask = (std::uint64_t{1} << grid.bits[1]) - 1;
  // Every element is written by the sort: no zero-filling first.
  index.n_points = m;
  index.row = std::make_unique_for_overwrite<std::int32_t[]>(m);
  index.x = std::make_unique_for_overwrite<double[]>(m);
  index.y = std::make_unique_for_overwrite<double[]>(m);
  index.z = std::make_unique_for_overwrite<double[]>(m);

  const int row_bits = std::bit_width(rows);
  if (row_bits + grid.key_bits() <= 64) {
    sort_into_cells<std::uint64_t>(
        position, skip, grid, row_bits,
        [&](std::uint64_t key, std::int32_t row) { return key << row_bits | static_cast<std::uint64_t>(row); },
        [](std::uint64_t word) { return word; },
        [&](std::uint64_t word) { return static_cast<std::int32_t>(word & ((std::uint64_t{1} << row_bits) - 1)); },
        index);
  } else {
    sort_into_cells<KeyAndRow>(
        position, skip, grid, 0, [](std::uint64_t key, std::int32_t row) { return KeyAndRow{key, row}; },
        [](const KeyAndRow& item) { return item.key; }, [](const KeyAndRow& item) { return item.row; }, index);
  }
  return index;
}

}  // namespace hvi::analysis::detail
