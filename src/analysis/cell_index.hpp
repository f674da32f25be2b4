#pragma once
// The voxels of thesis 4.5.2: points sorted into cubic cells no smaller than eps, so that two points
// closer than eps are in the same cell or in one of the 26 around it. Only occupied cells are
// stored, sorted by their (z, y, x) coordinates packed into one 64-bit key: the cells of one x-row
// are contiguous, and the neighbours of the next cell in key order are never before those of the
// current one, so one sweep with four monotone cursors finds every pair of neighbouring cells without
// a hash table or a dense grid over the bounding box (fragments fly far apart).
#include <cstdint>
#include <memory>
#include <span>
#include <vector>

namespace hvi::analysis::detail {

struct CellIndex {
  double eps2 = 0.0;                   // points closer than eps: squared distance below eps2
  std::size_t n_points = 0;
  std::unique_ptr<std::int32_t[]> row; // [points] table row of each sorted point
  std::unique_ptr<double[]> x, y, z;   // [points] positions in sorted order
  std::vector<std::uint64_t> key;      // [cells] packed (z, y, x) cell coordinates, increasing
  std::vector<std::int32_t> start;     // [cells + 1] first sorted point of each cell
  int y_shift = 0, z_shift = 0;        // bit offsets of the y and z coordinates in a key
  std::uint64_t x_mask = 0, y_mask = 0;

  std::size_t points() const { return n_points; }
  std::size_t cells() const { return key.size(); }
  // The neighbour test of (4.5.1), the same expression for every pair wherever it is evaluated.
  bool close(std::int32_t s, std::int32_t t) const {
    const double dx = x[s] - x[t], dy = y[s] - y[t], dz = z[s] - z[t];
    return dx * dx + dy * dy + dz * dz < eps2;
  }
};

// Sorts the rows of `position` ([3 rows]) into cells of edge at least eps (> 0), leaving out the
// rows r with skip[r] != 0 (`skip` empty: none).
CellIndex build_cell_index(std::span<const double> position, std::span<const std::uint8_t> skip, double eps);

// Calls visit(a, b) once for every unordered pair of distinct occupied cells that touch (share a
// face, an edge or a corner), with a < b.
template <class Visit>
void for_each_neighbour_cell_pair(const CellIndex& index, Visit&& visit) {
  const std::size_t n = index.cells();
  const auto& key = index.key;
  auto pack = [&](std::uint64_t ix, std::uint64_t iy, std::uint64_t iz) {
    return ix | iy << index.y_shift | iz << index.z_shift;
  };
  // The rows of cells after the current one in key order: (y + dy, z + dz), x from x - 1 to x + 1.
  // (The row (y, z) itself contributes only x + 1, the next key.) Keys leave one spare value on each
  // axis, so x + 1 and y + 1 never carry into the next field.
  struct Cursor {
    int dy, dz;
    std::size_t next;
  };
  Cursor cursors[4] = {{1, 0, 0}, {-1, 1, 0}, {0, 1, 0}, {1, 1, 0}};
  for (std::size_t c = 0; c < n; ++c) {
    const std::uint64_t ix = key[c] & index.x_mask;
    const std::uint64_t iy = (key[c] >> index.y_shift) & index.y_mask;
    const std::uint64_t iz = key[c] >> index.z_shift;
    if (c + 1 < n && key[c + 1] == key[c] + 1) visit(c, c + 1);
    for (Cursor& cursor : cursors) {
      if (cursor.dy < 0 && iy == 0) continue;
      const std::uint64_t ny = iy + cursor.dy, nz = iz + cursor.dz;
      const std::uint64_t lo = pack(ix > 0 ? ix - 1 : 0, ny, nz), hi = pack(ix + 1, ny, nz);
      while (cursor.next < n && key[cursor.next] < lo) ++cursor.next;
      for (std::size_t q = cursor.next; q < n && key[q] <= hi; ++q) visit(c, q);
    }
  }
}

}  // namespace hvi::analysis::detail
