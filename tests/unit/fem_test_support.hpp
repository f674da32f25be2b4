#pragma once
// Helpers shared by the FE unit tests and the hex benchmark: structured (optionally distorted) box
// meshes, element sets on them, materials, and an independent volume of a hexahedron.
#include <algorithm>
#include <array>
#include <cmath>
#include <cstddef>
#include <cstdint>
#include <vector>

#include "hvi/fem/element_set.hpp"
#include "hvi/fem/element_setup.hpp"
#include "hvi/fem/hex_geometry.hpp"
#include "hvi/material/material_model.hpp"

namespace hvi::test {

// A reproducible offset in [-1, 1) from integers (no global random state).
inline double hash_unit(std::uint64_t a, std::uint64_t b) {
  std::uint64_t h = a * 0x9E3779B97F4A7C15ull ^ (b + 0x632BE59BD9B4E019ull + (a << 6) + (a >> 2));
  h ^= h >> 33;
  h *= 0xFF51AFD7ED558CCDull;
  h ^= h >> 33;
  return static_cast<double>(h >> 11) * 0x1.0p-52 - 1.0;
}

// The unit cube [0,1]^3 in the node order of hex_geometry.hpp, each coordinate moved by up to
// `distortion` (0.2: a visibly warped element with non-planar faces, still far from inverted).
inline fem::HexVectors distorted_hex(double distortion, std::uint64_t seed = 1) {
  fem::HexVectors c;
  for (int I = 0; I < 8; ++I) {
    c.x[I] = 0.5 * (fem::kHexXi[I] + 1.0) + distortion * hash_unit(seed, 3 * I);
    c.y[I] = 0.5 * (fem::kHexEta[I] + 1.0) + distortion * hash_unit(seed, 3 * I + 1);
    c.z[I] = 0.5 * (fem::kHexZeta[I] + 1.0) + distortion * hash_unit(seed, 3 * I + 2);
  }
  return c;
}

// Volume by 24 tetrahedra: each face split into 4 triangles at its centre (the mean of its corners),
// each triangle joined to the element centre. This is exact for the trilinear hexahedron (each
// bilinear face encloses the same volume as its 4 triangles), and shares nothing with the
// Flanagan-Belytschko formula.
inline double tetrahedral_volume(const fem::HexVectors& c) {
  constexpr int faces[6][4] = {{0, 3, 2, 1}, {4, 5, 6, 7}, {0, 1, 5, 4}, {1, 2, 6, 5}, {2, 3, 7, 6}, {3, 0, 4, 7}};
  double centre[3] = {0, 0, 0};
  for (int I = 0; I < 8; ++I) {
    centre[0] += c.x[I] / 8;
    centre[1] += c.y[I] / 8;
    centre[2] += c.z[I] / 8;
  }
  auto point = [&](int I) { return std::array<double, 3>{c.x[I], c.y[I], c.z[I]}; };
  double volume = 0.0;
  for (const auto& f : faces) {
    std::array<double, 3> fc{0, 0, 0};
    for (int k = 0; k < 4; ++k)
      for (int d = 0; d < 3; ++d) fc[d] += point(f[k])[d] / 4;
    for (int k = 0; k < 4; ++k) {
      const auto a = point(f[k]), b = point(f[(k + 1) % 4]);
      double u[3], v[3], w[3];
      for (int d = 0; d < 3; ++d) {
        u[d] = a[d] - centre[d];
        v[d] = b[d] - centre[d];
        w[d] = fc[d] - centre[d];
      }
      volume += (u[0] * (v[1] * w[2] - v[2] * w[1]) + u[1] * (v[2] * w[0] - v[0] * w[2]) +
                 u[2] * (v[0] * w[1] - v[1] * w[0])) / 6.0;
    }
  }
  return volume;
}

// A structured box of n^3 elements of edge h; interior nodes moved by up to distortion * h.
struct BoxMesh {
  int n = 1;
  double h = 1.0;
  std::vector<double> position;        // [3 nodes]
  std::vector<std::int64_t> connectivity;  // [8 elements]
  std::size_t nodes() const { return position.size() / 3; }
  std::size_t elements() const { return connectivity.size() / 8; }
  std::int64_t node(int i, int j, int k) const { return (static_cast<std::int64_t>(k) * (n + 1) + j) * (n + 1) + i; }
  bool interior(std::size_t node_index) const {
    const int i = static_cast<int>(node_index % (n + 1)), j = static_cast<int>(node_index / (n + 1) % (n + 1));
    const int k = static_cast<int>(node_index / ((n + 1) * (n + 1)));
    return i > 0 && i < n && j > 0 && j < n && k > 0 && k < n;
  }
};

inline BoxMesh box_mesh(int n, double h, double distortion = 0.0) {
  BoxMesh m;
  m.n = n;
  m.h = h;
  m.position.resize(3 * static_cast<std::size_t>((n + 1) * (n + 1) * (n + 1)));
  for (int k = 0; k <= n; ++k)
    for (int j = 0; j <= n; ++j)
      for (int i = 0; i <= n; ++i) {
        const std::size_t p = static_cast<std::size_t>(m.node(i, j, k));
        const double shift = m.interior(p) ? distortion * h : 0.0;
        m.position[3 * p] = i * h + shift * hash_unit(p, 0);
        m.position[3 * p + 1] = j * h + shift * hash_unit(p, 1);
        m.position[3 * p + 2] = k * h + shift * hash_unit(p, 2);
      }
  for (int k = 0; k < n; ++k)
    for (int j = 0; j < n; ++j)
      for (int i = 0; i < n; ++i) {
        const std::int64_t nodes[8] = {m.node(i, j, k),         m.node(i + 1, j, k),         m.node(i + 1, j + 1, k),
                                       m.node(i, j + 1, k),     m.node(i, j, k + 1),         m.node(i + 1, j, k + 1),
                                       m.node(i + 1, j + 1, k + 1), m.node(i, j + 1, k + 1)};
        m.connectivity.insert(m.connectivity.end(), nodes, nodes + 8);
      }
  return m;
}

// Elements of material 0 on the mesh's current node positions, initialised (element_setup.hpp).
inline fem::ElementSet element_set(const std::vector<std::int64_t>& connectivity, const std::vector<double>& position,
                                   const std::vector<material::MaterialModel>& materials,
                                   fem::ElementFormulation formulation = fem::ElementFormulation::OnePoint) {
  fem::ElementSet set(formulation);
  const std::size_t n = connectivity.size() / 8;
  set.table.resize(n);
  set.n_owned = n;
  auto conn = set.connectivity();
  std::copy(connectivity.begin(), connectivity.end(), conn.begin());
  auto id = set.id();
  for (std::size_t e = 0; e < n; ++e) id[e] = e;
  fem::initialize_elements(set, position, materials);
  return set;
}

inline std::vector<double> as_positions(const fem::HexVectors& c) {
  std::vector<double> x(24);
  for (int I = 0; I < 8; ++I) {
    x[3 * I] = c.x[I];
    x[3 * I + 1] = c.y[I];
    x[3 * I + 2] = c.z[I];
  }
  return x;
}
inline const std::vector<std::int64_t> kOneHex = {0, 1, 2, 3, 4, 5, 6, 7};

// Elastic steel: rho0 7850, G 80 GPa, linear EOS K 160 GPa (c = sqrt((K + 4G/3)/rho0) ~ 5.8 km/s).
inline material::MaterialModel elastic_solid(double bulk_modulus = 160e9, double shear_modulus = 80e9) {
  deck::Material m;
  m.density = 7850.0;
  m.shear_modulus = shear_modulus;
  m.eos.kind = deck::EosKind::Linear;
  m.eos.bulk_modulus = bulk_modulus;
  m.strength.kind = deck::StrengthKind::Elastic;
  return material::MaterialModel::from_deck(m);
}

// Elastic-plastic steel with linear hardening: yield 350 MPa, tangent modulus 2 GPa.
inline material::MaterialModel plastic_steel() {
  deck::Material m;
  m.density = 7850.0;
  m.shear_modulus = 80e9;
  m.youngs_modulus = 210e9;
  m.eos.kind = deck::EosKind::Linear;
  m.eos.bulk_modulus = 175e9;
  m.strength.kind = deck::StrengthKind::LinearHardening;
  m.strength.yield_stress = 350e6;
  m.strength.tangent_modulus = 2e9;
  return material::MaterialModel::from_deck(m);
}

// Ideal gas (gamma 1.4, rho0 1), no strength: a hydro-only material.
inline material::MaterialModel ideal_gas() {
  deck::Material m;
  m.density = 1.0;
  m.eos.kind = deck::EosKind::IdealGas;
  m.eos.gamma = 1.4;
  return material::MaterialModel::from_deck(m);
}

}  // namespace hvi::test
