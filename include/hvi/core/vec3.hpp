#pragma once
// Small helpers for 3-vectors stored as three consecutive doubles (positions, velocities, normals).

namespace hvi {

inline double dot3(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace hvi
