// Corner Jacobians, exact element volumes and the quality summary of a hex mesh (hex_mesh.hpp).
#include <algorithm>
#include <cmath>
#include <limits>

#include "hvi/geometry/hex_mesh.hpp"

namespace hvi::geometry {

namespace {

// Reference coordinates of the 8 nodes, in node order.
constexpr int kCorner[8][3] = {{-1, -1, -1}, {1, -1, -1}, {1, 1, -1}, {-1, 1, -1},
                               {-1, -1, 1},  {1, -1, 1},  {1, 1, 1},  {-1, 1, 1}};

// The node at reference corner (sx, sy, sz), each +-1.
int corner_node(int sx, int sy, int sz) {
  const int bottom = sy < 0 ? (sx < 0 ? 0 : 1) : (sx < 0 ? 3 : 2);
  return sz < 0 ? bottom : bottom + 4;
}

Vec3 sub(const Vec3& a, const Vec3& b) { return {a[0] - b[0], a[1] - b[1], a[2] - b[2]}; }
double norm(const Vec3& a) { return std::sqrt(a[0] * a[0] + a[1] * a[1] + a[2] * a[2]); }
double triple(const Vec3& a, const Vec3& b, const Vec3& c) {
  return a[0] * (b[1] * c[2] - b[2] * c[1]) - a[1] * (b[0] * c[2] - b[2] * c[0]) +
         a[2] * (b[0] * c[1] - b[1] * c[0]);
}

// At a corner the trilinear map is linear along each of its three edges, so dx/dxi there is half
// the edge vector from the xi = -1 to the xi = +1 end (likewise eta, zeta).
std::array<Vec3, 3> corner_edges(const HexMesh& mesh, const HexNodes& hex, int corner) {
  const int* c = kCorner[corner];
  std::array<Vec3, 3> edges;
  for (int d = 0; d < 3; ++d) {
    int lo[3] = {c[0], c[1], c[2]};
    int hi[3] = {c[0], c[1], c[2]};
    lo[d] = -1;
    hi[d] = 1;
    edges[d] = sub(mesh.node[hex[corner_node(hi[0], hi[1], hi[2])]],
                   mesh.node[hex[corner_node(lo[0], lo[1], lo[2])]]);
  }
  return edges;
}

double jacobian_at(const HexMesh& mesh, const HexNodes& hex, double xi, double eta, double zeta) {
  Vec3 d[3] = {{0, 0, 0}, {0, 0, 0}, {0, 0, 0}};  // dx/dxi, dx/deta, dx/dzeta
  for (int a = 0; a < 8; ++a) {
    const double fx = 1 + xi * kCorner[a][0], fy = 1 + eta * kCorner[a][1], fz = 1 + zeta * kCorner[a][2];
    const double dn[3] = {kCorner[a][0] * fy * fz / 8, kCorner[a][1] * fx * fz / 8, kCorner[a][2] * fx * fy / 8};
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 3; ++i) d[j][i] += mesh.node[hex[a]][i] * dn[j];
  }
  return triple(d[0], d[1], d[2]);
}

}  // namespace

std::array<double, 8> corner_jacobians(const HexMesh& mesh, std::size_t e) {
  std::array<double, 8> jacobians;
  for (int corner = 0; corner < 8; ++corner) {
    const auto edges = corner_edges(mesh, mesh.element[e], corner);
    jacobians[corner] = triple(edges[0], edges[1], edges[2]) / 8.0;
  }
  return jacobians;
}

double hex_volume(const HexMesh& mesh, std::size_t e) {
  const double g = 1.0 / std::sqrt(3.0);
  double volume = 0.0;
  for (int corner = 0; corner < 8; ++corner)
    volume += jacobian_at(mesh, mesh.element[e], g * kCorner[corner][0], g * kCorner[corner][1],
                          g * kCorner[corner][2]);
  return volume;
}

HexMeshQuality measure_hex_mesh(const HexMesh& mesh) {
  HexMeshQuality q;
  q.nodes = mesh.node.size();
  q.elements = mesh.element.size();
  if (mesh.element.empty()) return q;
  constexpr double kInf = std::numeric_limits<double>::infinity();
  q.min_jacobian = q.min_scaled_jacobian = q.min_edge = kInf;
  q.max_jacobian = q.max_edge = -kInf;
  for (std::size_t e = 0; e < mesh.element.size(); ++e) {
    for (int corner = 0; corner < 8; ++corner) {
      const auto edges = corner_edges(mesh, mesh.element[e], corner);
      const double det = triple(edges[0], edges[1], edges[2]);
      const double lengths = norm(edges[0]) * norm(edges[1]) * norm(edges[2]);
      q.min_jacobian = std::min(q.min_jacobian, det / 8.0);
      q.max_jacobian = std::max(q.max_jacobian, det / 8.0);
      q.min_scaled_jacobian = std::min(q.min_scaled_jacobian, lengths > 0 ? det / lengths : 0.0);
      // Each edge is seen from both of its corners; that costs nothing worth avoiding here.
      for (const Vec3& edge : edges) {
        q.min_edge = std::min(q.min_edge, norm(edge));
        q.max_edge = std::max(q.max_edge, norm(edge));
      }
    }
    q.volume += hex_volume(mesh, e);
  }
  return q;
}

}  // namespace hvi::geometry
