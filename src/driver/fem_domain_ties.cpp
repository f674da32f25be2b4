// FemDomain: what the ties with offset need of the mesh (fem_domain.hpp, driver/ties.hpp): the
// exposed faces a particle can be tied to, and the faces of owned elements by id.
#include <algorithm>

#include "hvi/driver/fem_domain.hpp"
#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::driver {

std::vector<ExposedFace> FemDomain::exposed_faces(int body) const {
  std::vector<ExposedFace> faces;
  if (!has_faces_) return faces;
  const auto id = elements_.id();
  const auto element_body = elements_.i32(elements_.col.body);
  const auto eroded = elements_.u8(elements_.col.eroded);
  for (std::size_t e = 0; e < elements_.n_owned; ++e) {
    if (element_body[e] != body || eroded[e]) continue;
    for (int f = 0; f < 6; ++f) {
      const std::size_t k = 6 * e + f;
      if (face_across_[k] >= 0 && !across_eroded_[k]) continue;
      faces.push_back({static_cast<std::int64_t>(6 * id[e]) + f, face_corners(e, f)});
    }
  }
  return faces;
}

std::int64_t FemDomain::element_row(std::uint64_t id) const {
  const auto ids = elements_.id().first(elements_.n_owned);  // sorted by id
  const auto at = std::lower_bound(ids.begin(), ids.end(), id);
  return at != ids.end() && *at == id ? at - ids.begin() : -1;
}

std::array<std::int32_t, 4> FemDomain::face_rows(std::size_t row, int face) const {
  const auto conn = elements_.connectivity();
  std::array<std::int32_t, 4> rows;
  for (int j = 0; j < 4; ++j) rows[j] = static_cast<std::int32_t>(conn[8 * row + geometry::kHexFaceCorners[face][j]]);
  return rows;
}

std::array<double, 12> FemDomain::face_corners(std::size_t row, int face) const {
  const auto x = nodes_.f64(nodes_.col.position);
  std::array<double, 12> corners;
  const std::array<std::int32_t, 4> rows = face_rows(row, face);
  for (int j = 0; j < 4; ++j)
    for (int c = 0; c < 3; ++c) corners[3 * j + c] = x[3 * rows[j] + c];
  return corners;
}

}  // namespace hvi::driver
