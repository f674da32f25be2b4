#include "hvi/fem/hex_geometry.hpp"

#include <algorithm>
#include <cmath>

#include "hex_lanes.hpp"

namespace hvi::fem {

namespace {

// dV/dx_I involves the six nodes that share a face with node I. For node 0 they are, in order, the
// edge neighbour along xi (1), the face-diagonal node in the bottom face (2), the edge neighbour along
// eta (3), the one along zeta (4), and the face-diagonal nodes of the two side faces (5, 7):
//   12 dV/dx_0 = y1 (z4 + z5 - z2 - z3) + y2 (z1 - z3) + y3 (z1 + z2 - z4 - z7)
//              + y4 (z3 + z7 - z1 - z5) + y5 (z4 - z1) + y7 (z3 - z4),
// obtained by integrating det J over the parent cube. Every other node's row is the same formula
// with its own neighbours, found by the rotation of the cube that takes node 0 to it; dV/dy and
// dV/dz follow by the cyclic permutation x -> y -> z -> x.
constexpr int kFaceNeighbours[8][6] = {
    {1, 2, 3, 4, 5, 7}, {0, 4, 5, 2, 3, 6}, {3, 0, 1, 6, 7, 5}, {2, 6, 7, 0, 1, 4},
    {5, 1, 0, 7, 6, 3}, {4, 7, 6, 1, 0, 2}, {7, 3, 2, 5, 4, 1}, {6, 5, 4, 3, 2, 0}};

#if defined(__AVX512F__)
// With AVX-512 the 8 nodes' values of a coordinate fill one register (hex_lanes.hpp) and the k-th
// face neighbour of every node is one lane permutation of it (vpermpd), so the 24 rows of B cost 18
// permutations and about 50 vector operations instead of 24 scalar sums of 6 indexed products: the
// scalar form was 21 % of a sphere-plate run's profile. (Emulated on narrower vectors, the
// permutations cost more than they save: a build without -march=native takes the scalar form.)
typedef long long LaneIndex __attribute__((vector_size(64)));

inline Lanes load_lanes(const double* v) {
  Lanes l;
  __builtin_memcpy(&l, v, sizeof l);
  return l;
}

// kFaceNeighbours by column: lane I of slot k holds node I's k-th face neighbour.
constexpr LaneIndex neighbour_slot(int k) {
  LaneIndex slot{};
  for (int I = 0; I < 8; ++I) slot[I] = kFaceNeighbours[I][k];
  return slot;
}

// A coordinate at the six face neighbours of every node: n[k][I] = value at kFaceNeighbours[I][k].
struct NeighbourLanes {
  Lanes n[6];
};
inline NeighbourLanes neighbours_of(const Lanes& v) {
  NeighbourLanes out;
  out.n[0] = __builtin_shuffle(v, neighbour_slot(0));
  out.n[1] = __builtin_shuffle(v, neighbour_slot(1));
  out.n[2] = __builtin_shuffle(v, neighbour_slot(2));
  out.n[3] = __builtin_shuffle(v, neighbour_slot(3));
  out.n[4] = __builtin_shuffle(v, neighbour_slot(4));
  out.n[5] = __builtin_shuffle(v, neighbour_slot(5));
  return out;
}

// 12 dV/da_I of every node I for the axis a whose cyclic successors have neighbour values P and Q
// (the formula above, neighbours a, b, c, d, e, g = slots 0..5).
inline Lanes volume_derivative(const NeighbourLanes& P, const NeighbourLanes& Q) {
  const Lanes *p = P.n, *q = Q.n;
  return p[0] * (q[3] + q[4] - q[1] - q[2]) + p[1] * (q[0] - q[2]) + p[2] * (q[0] + q[1] - q[3] - q[5]) +
         p[3] * (q[2] + q[5] - q[0] - q[4]) + p[4] * (q[3] - q[0]) + p[5] * (q[2] - q[3]);
}

#else
// 12 dV/da_I for the axis a whose cyclic successors are the coordinate arrays p and q.
inline double volume_derivative(const int* n, const double* p, const double* q) {
  const int a = n[0], b = n[1], c = n[2], d = n[3], e = n[4], g = n[5];
  return p[a] * (q[d] + q[e] - q[b] - q[c]) + p[b] * (q[a] - q[c]) + p[c] * (q[a] + q[b] - q[d] - q[g]) +
         p[d] * (q[c] + q[g] - q[a] - q[e]) + p[e] * (q[d] - q[a]) + p[g] * (q[c] - q[d]);
}
#endif

// The six faces, each as its four nodes in order around it.
constexpr int kFaces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};

}  // namespace

void calc_volume_gradient(const HexVectors& c, HexVectors& b) {
#if defined(__AVX512F__)
  const Lanes x = load_lanes(c.x), y = load_lanes(c.y), z = load_lanes(c.z);
  const NeighbourLanes nx = neighbours_of(x), ny = neighbours_of(y), nz = neighbours_of(z);
  const Lanes twelfth = Lanes{} + 1.0 / 12.0;
  store_lanes(twelfth * volume_derivative(ny, nz), b.x);
  store_lanes(twelfth * volume_derivative(nz, nx), b.y);
  store_lanes(twelfth * volume_derivative(nx, ny), b.z);
#else
  constexpr double twelfth = 1.0 / 12.0;
  // Unrolled, the neighbour table turns into constant offsets (no indexed loads in the hot loop).
#pragma GCC unroll 8
  for (int I = 0; I < 8; ++I) {
    const int* n = kFaceNeighbours[I];
    b.x[I] = twelfth * volume_derivative(n, c.y, c.z);
    b.y[I] = twelfth * volume_derivative(n, c.z, c.x);
    b.z[I] = twelfth * volume_derivative(n, c.x, c.y);
  }
#endif
}

double hex_volume(const HexVectors& c, const HexVectors& b) {
  double v = 0.0;
  for (int I = 0; I < 8; ++I) v += c.x[I] * b.x[I] + c.y[I] * b.y[I] + c.z[I] * b.z[I];
  return v / 3.0;
}

double characteristic_length(const HexVectors& c, double volume) {
  double max_area2 = 0.0;  // (2 A)^2
  for (const auto& f : kFaces) {
    const double d1[3] = {c.x[f[2]] - c.x[f[0]], c.y[f[2]] - c.y[f[0]], c.z[f[2]] - c.z[f[0]]};
    const double d2[3] = {c.x[f[3]] - c.x[f[1]], c.y[f[3]] - c.y[f[1]], c.z[f[3]] - c.z[f[1]]};
    const double n[3] = {d1[1] * d2[2] - d1[2] * d2[1], d1[2] * d2[0] - d1[0] * d2[2], d1[0] * d2[1] - d1[1] * d2[0]};
    max_area2 = std::max(max_area2, n[0] * n[0] + n[1] * n[1] + n[2] * n[2]);
  }
  return max_area2 > 0.0 ? 2.0 * volume / std::sqrt(max_area2) : 0.0;
}

double cofactors(const double J[3][3], double C[3][3]) {
  C[0][0] = J[1][1] * J[2][2] - J[1][2] * J[2][1];
  C[0][1] = J[1][2] * J[2][0] - J[1][0] * J[2][2];
  C[0][2] = J[1][0] * J[2][1] - J[1][1] * J[2][0];
  C[1][0] = J[0][2] * J[2][1] - J[0][1] * J[2][2];
  C[1][1] = J[0][0] * J[2][2] - J[0][2] * J[2][0];
  C[1][2] = J[0][1] * J[2][0] - J[0][0] * J[2][1];
  C[2][0] = J[0][1] * J[1][2] - J[0][2] * J[1][1];
  C[2][1] = J[0][2] * J[1][0] - J[0][0] * J[1][2];
  C[2][2] = J[0][0] * J[1][1] - J[0][1] * J[1][0];
  return J[0][0] * C[0][0] + J[0][1] * C[0][1] + J[0][2] * C[0][2];
}

double shape_gradient_at(const HexVectors& c, double xi, double eta, double zeta, HexVectors& grad) {
  double dxi[8], deta[8], dzeta[8];  // dN_I / d(xi, eta, zeta)
  for (int I = 0; I < 8; ++I) {
    const double a = 1.0 + kHexXi[I] * xi, b = 1.0 + kHexEta[I] * eta, g = 1.0 + kHexZeta[I] * zeta;
    dxi[I] = 0.125 * kHexXi[I] * b * g;
    deta[I] = 0.125 * kHexEta[I] * a * g;
    dzeta[I] = 0.125 * kHexZeta[I] * a * b;
  }
  double J[3][3] = {};  // J_ij = dx_i / dxi_j
  for (int I = 0; I < 8; ++I) {
    const double* d[3] = {&dxi[I], &deta[I], &dzeta[I]};
    for (int j = 0; j < 3; ++j) {
      J[0][j] += c.x[I] * *d[j];
      J[1][j] += c.y[I] * *d[j];
      J[2][j] += c.z[I] * *d[j];
    }
  }
  double C[3][3];
  const double det = cofactors(J, C);
  if (!(det > 0.0)) return det;
  const double inv = 1.0 / det;
  // dN/dx_i = sum_j (J^-1)_ji dN/dxi_j = sum_j C_ij dN/dxi_j / det J.
  for (int I = 0; I < 8; ++I) {
    grad.x[I] = inv * (C[0][0] * dxi[I] + C[0][1] * deta[I] + C[0][2] * dzeta[I]);
    grad.y[I] = inv * (C[1][0] * dxi[I] + C[1][1] * deta[I] + C[1][2] * dzeta[I]);
    grad.z[I] = inv * (C[2][0] * dxi[I] + C[2][1] * deta[I] + C[2][2] * dzeta[I]);
  }
  return det;
}

}  // namespace hvi::fem
