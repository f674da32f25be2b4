// Hexahedron geometry (hex_geometry.hpp): the Flanagan-Belytschko volume and its gradient B against
// an independent tetrahedral volume, the Gauss-point Jacobians, and L_e = V / A_max.
#include <gtest/gtest.h>

#include <cmath>

#include "fem_test_support.hpp"
#include "hvi/fem/hex_geometry.hpp"

namespace {

using hvi::fem::HexVectors;

// A warped element (every node moved by up to 0.25 of the edge, faces not planar): the exact
// trilinear volume (1/3) sum x . B equals the 24-tetrahedron volume to round-off.
TEST(FemHexGeometry, VolumeOfDistortedHexMatchesTetrahedra) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const HexVectors c = hvi::test::distorted_hex(0.25, seed);
    HexVectors B;
    hvi::fem::calc_volume_gradient(c, B);
    const double tets = hvi::test::tetrahedral_volume(c);
    EXPECT_NEAR(hvi::fem::hex_volume(c, B), tets, 1e-14) << "seed " << seed;
    EXPECT_GT(std::abs(tets - 1.0), 0.01);  // really distorted
  }
}

// B_iI = dV/dx_iI: central differences of the tetrahedral volume (a cubic in x, so the central
// difference is exact up to h^2 times its third derivative, ~1e-12 here).
TEST(FemHexGeometry, GradientIsDerivativeOfVolume) {
  HexVectors c = hvi::test::distorted_hex(0.2, 7);
  HexVectors B;
  hvi::fem::calc_volume_gradient(c, B);
  const double h = 1e-6;
  double* axes[3] = {c.x, c.y, c.z};
  const double* grads[3] = {B.x, B.y, B.z};
  for (int d = 0; d < 3; ++d)
    for (int I = 0; I < 8; ++I) {
      const double keep = axes[d][I];
      axes[d][I] = keep + h;
      const double plus = hvi::test::tetrahedral_volume(c);
      axes[d][I] = keep - h;
      const double minus = hvi::test::tetrahedral_volume(c);
      axes[d][I] = keep;
      EXPECT_NEAR(grads[d][I], (plus - minus) / (2 * h), 1e-9) << "axis " << d << " node " << I;
    }
}

// The eight Gauss-point Jacobians (unit weights) integrate det J exactly: their sum is the volume,
// and sum_g det J_g grad N_I(g) is the same B.
TEST(FemHexGeometry, GaussPointsIntegrateVolumeAndGradientExactly) {
  const HexVectors c = hvi::test::distorted_hex(0.2, 3);
  HexVectors B, sum{};
  hvi::fem::calc_volume_gradient(c, B);
  double volume = 0.0;
  for (int g = 0; g < 8; ++g) {
    const double a = hvi::fem::kGaussAbscissa;
    HexVectors grad;
    const double det = hvi::fem::shape_gradient_at(c, a * hvi::fem::kHexXi[g], a * hvi::fem::kHexEta[g],
                                                   a * hvi::fem::kHexZeta[g], grad);
    ASSERT_GT(det, 0.0);
    volume += det;
    for (int I = 0; I < 8; ++I) {
      sum.x[I] += det * grad.x[I];
      sum.y[I] += det * grad.y[I];
      sum.z[I] += det * grad.z[I];
    }
  }
  EXPECT_NEAR(volume, hvi::test::tetrahedral_volume(c), 1e-14);
  for (int I = 0; I < 8; ++I) {
    EXPECT_NEAR(sum.x[I], B.x[I], 1e-14);
    EXPECT_NEAR(sum.y[I], B.y[I], 1e-14);
    EXPECT_NEAR(sum.z[I], B.z[I], 1e-14);
  }
}

// A 2 x 3 x 5 box: V = 30, the largest face 3 x 5, so L_e = 2 (the shortest edge). A unit cube: 1.
TEST(FemHexGeometry, CharacteristicLengthIsVolumeOverLargestFace) {
  HexVectors c;
  for (int I = 0; I < 8; ++I) {
    c.x[I] = 1.0 * (hvi::fem::kHexXi[I] + 1.0);
    c.y[I] = 1.5 * (hvi::fem::kHexEta[I] + 1.0);
    c.z[I] = 2.5 * (hvi::fem::kHexZeta[I] + 1.0);
  }
  HexVectors B;
  hvi::fem::calc_volume_gradient(c, B);
  const double volume = hvi::fem::hex_volume(c, B);
  EXPECT_NEAR(volume, 30.0, 1e-13);
  EXPECT_NEAR(hvi::fem::characteristic_length(c, volume), 2.0, 1e-14);
  const HexVectors cube = hvi::test::distorted_hex(0.0);
  EXPECT_NEAR(hvi::fem::characteristic_length(cube, 1.0), 1.0, 1e-15);
}

}  // namespace
