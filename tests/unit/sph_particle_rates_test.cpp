// The SPH pair loops (thesis 3.3.2-3.3.4, particle_rates.hpp) on a 10 x 10 x 10 block of a cubic
// lattice (dx = 1 mm, h = 1.3 dx, cubic spline): the corrected velocity gradient is exact for
// linear fields at every particle, the plain one is the lattice factor kappa times the exact one at
// interior particles; a uniform stress exerts no force inside; the pair forces conserve momentum and,
// paired with their L, energy (with and without artificial viscosity).
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <cmath>
#include <random>
#include <vector>

#include "hvi/sph/neighbour_list.hpp"
#include "hvi/sph/particle_rates.hpp"
#include "sph_test_support.hpp"

namespace {

using hvi::deck::ArtificialViscosity;
using hvi::deck::KernelKind;
using hvi::sph::PairForm;
using hvi::test::LatticeBlock;

constexpr int kN = 10;
constexpr double kDx = 1e-3;
constexpr double kH = 1.3 * kDx;
constexpr double kRho = 7850.0;

// A lattice block with its neighbour list and the buffers of both pair loops.
struct BlockRates {
  LatticeBlock block;
  hvi::sph::NeighbourList list;
  std::vector<double> velocity, L, B, scratch;
  std::vector<double> sound_speed, pair_stress, acceleration, heating, signal;
  ArtificialViscosity viscosity{0.0, 0.0, 0.01};
  std::vector<double> switch_factor;  // the viscosity switch f per particle; empty: none
  std::vector<std::uint8_t> solid;    // KinematicsInput::solid; empty: every neighbour counts

  BlockRates() : block(hvi::test::make_lattice_block(kN, kDx, kH, kRho)) {
    const std::size_t n = block.size();
    // A skin, so that the list also holds pairs beyond the kernel support which the loops must skip.
    hvi::sph::build_neighbour_list(block.position, block.smoothing_length, {}, n, 2.0, 0.3 * kH, list);
    velocity.assign(3 * n, 0.0);
    L.assign(9 * n, 0.0);
    B.assign(6 * n, 0.0);
    scratch.assign(15 * n, 0.0);
    sound_speed.assign(n, 4500.0);
    pair_stress.assign(9 * n, 0.0);
    acceleration.assign(3 * n, 0.0);
    heating.assign(n, 0.0);
    signal.assign(n, 0.0);
  }
  std::size_t size() const { return block.size(); }

  hvi::sph::KinematicsInput kinematics() const {
    return {block.position, velocity, block.mass, block.smoothing_length, block.density, size(), &list, {}, solid};
  }
  void velocity_gradient(PairForm form) {
    hvi::sph::calc_velocity_gradient_for_particles(KernelKind::CubicSpline, form, kinematics(), {L, B, scratch});
  }
  // Pair stresses from per-particle deviators s ([6 n], Voigt) and pressures p, with B of the last
  // velocity_gradient call.
  void set_stress(PairForm form, const std::vector<double>& s, const std::vector<double>& p) {
    for (std::size_t a = 0; a < size(); ++a)
      hvi::sph::calc_pair_stress(form, &s[6 * a], p[a], block.density[a], &B[6 * a], &pair_stress[9 * a]);
  }
  void forces(PairForm form) {
    hvi::sph::ForceInput in{kinematics(), sound_speed, pair_stress, viscosity, switch_factor};
    hvi::sph::calc_forces_for_particles(KernelKind::CubicSpline, form, in, {acceleration, heating, signal});
  }
  Eigen::Matrix3d gradient_of(std::size_t a) const {
    return Eigen::Map<const Eigen::Matrix<double, 3, 3, Eigen::RowMajor>>(&L[9 * a]);
  }
  Eigen::Vector3d x(std::size_t a) const { return {block.position[3 * a], block.position[3 * a + 1], block.position[3 * a + 2]}; }
};

// sigma = s - p I as a 3x3 matrix from the Voigt deviator (xx, yy, zz, yz, xz, xy).
Eigen::Matrix3d full_stress(const double* s, double p) {
  Eigen::Matrix3d sigma;
  sigma << s[0] - p, s[5], s[4], s[5], s[1] - p, s[3], s[4], s[3], s[2] - p;
  return sigma;
}

const Eigen::Matrix3d kA = (Eigen::Matrix3d() << 310.0, -520.0, 140.0, 75.0, -230.0, 610.0, -480.0, 90.0, 170.0).finished();
const Eigen::Vector3d kOffset(12.0, -7.0, 3.0);

void set_linear_velocity(BlockRates& rates, const Eigen::Matrix3d& A, const Eigen::Vector3d& b) {
  for (std::size_t a = 0; a < rates.size(); ++a) {
    const Eigen::Vector3d v = A * rates.x(a) + b;
    for (int c = 0; c < 3; ++c) rates.velocity[3 * a + c] = v[c];
  }
}

// Random velocities, densities (around kRho) and stresses, reproducible.
struct RandomState {
  std::vector<double> s, p;
};
RandomState randomise(BlockRates& rates, unsigned seed) {
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  RandomState state;
  for (std::size_t a = 0; a < rates.size(); ++a) {
    for (int c = 0; c < 3; ++c) rates.velocity[3 * a + c] = 50.0 * u(gen);
    rates.block.density[a] = kRho * (1.0 + 0.05 * u(gen));
    rates.block.mass[a] = kRho * kDx * kDx * kDx * (1.0 + 0.1 * u(gen));
    for (int c = 0; c < 6; ++c) state.s.push_back(2e8 * u(gen));
    state.p.push_back(1e9 * u(gen));
  }
  return state;
}

TEST(SphParticleRates, CorrectedGradientIsExactForLinearFieldsEverywhere) {
  BlockRates rates;
  set_linear_velocity(rates, kA, kOffset);
  rates.velocity_gradient(PairForm::Corrected);
  const double scale = kA.norm();
  for (std::size_t a = 0; a < rates.size(); ++a)
    ASSERT_LT((rates.gradient_of(a) - kA).norm(), 1e-10 * scale)
        << "particle " << a << " depth " << rates.block.depth(a) << "\n" << rates.gradient_of(a);
}

// The exactness does not rest on the lattice: L_a = A M_a M_a^-1 for any positions and volumes, as
// long as the sums for T and M use the same weights V_b. Jittered positions (0.2 dx), random masses,
// densities and h. Every particle is exact here: the smallest eigenvalue of a moment matrix stays
// above 0.2 of the mean one (the clamp of particle_rates.cpp; on the regular lattice the smallest is
// 0.2116 at a corner, 0.276 at an edge, 0.497 on a face, the mean about 0.5-0.7).
TEST(SphParticleRates, CorrectedGradientIsExactOnAnIrregularCloud) {
  BlockRates rates;
  std::mt19937 gen(23u);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (double& x : rates.block.position) x += 0.2 * kDx * u(gen);
  for (std::size_t a = 0; a < rates.size(); ++a) {
    rates.block.mass[a] *= 1.0 + 0.2 * u(gen);
    rates.block.density[a] *= 1.0 + 0.1 * u(gen);
    rates.block.smoothing_length[a] *= 1.0 + 0.1 * u(gen);
  }
  hvi::sph::build_neighbour_list(rates.block.position, rates.block.smoothing_length, {}, rates.size(), 2.0, 0.3 * kH,
                                 rates.list);
  set_linear_velocity(rates, kA, kOffset);
  rates.velocity_gradient(PairForm::Corrected);
  for (std::size_t a = 0; a < rates.size(); ++a)
    ASSERT_LT((rates.gradient_of(a) - kA).norm(), 1e-10 * kA.norm()) << "particle " << a;
}

// The plain sum (3.3.13) at an interior particle: v_b - v_a = A (x_b - x_a), so
// L_a = A sum_b V_b (x_b - x_a) (x) grad_a W_ab = kappa A with the lattice factor kappa (0.99348 for
// h = 1.3 dx), computed here from the hand-coded kernel. Particles at least 2h from the surface.
TEST(SphParticleRates, PlainGradientIsLatticeFactorTimesExactInside) {
  BlockRates rates;
  set_linear_velocity(rates, kA, kOffset);
  rates.velocity_gradient(PairForm::Plain);
  const double kappa = hvi::test::cubic_spline_lattice_factor(kDx, kH);
  ASSERT_NEAR(kappa, 0.99348, 1e-5);
  int interior = 0;
  for (std::size_t a = 0; a < rates.size(); ++a) {
    if (rates.block.depth(a) * kDx < 2.0 * kH) continue;
    ++interior;
    EXPECT_LT((rates.gradient_of(a) - kappa * kA).norm(), 1e-10 * kA.norm()) << "particle " << a;
    // The tolerance for the uncorrected form does not hold: the error is kappa - 1 = -0.65 %.
    EXPECT_GT((rates.gradient_of(a) - kA).norm(), 1e-3 * kA.norm());
    for (int c = 0; c < 6; ++c) EXPECT_EQ(rates.B[6 * a + c], c < 3 ? 1.0 : 0.0);
  }
  EXPECT_EQ(interior, 4 * 4 * 4);
}

// At the surface the plain sum misses the neighbours outside: a uniform expansion v = x gives
// tr L well below 3 at a corner (only about an eighth of the kernel is filled).
TEST(SphParticleRates, PlainGradientUnderestimatesAtTheSurface) {
  BlockRates rates;
  set_linear_velocity(rates, Eigen::Matrix3d::Identity() * 100.0, Eigen::Vector3d::Zero());
  rates.velocity_gradient(PairForm::Plain);
  const Eigen::Matrix3d corner = rates.gradient_of(rates.block.index(0, 0, 0));
  EXPECT_LT(corner.trace(), 0.8 * 300.0);
}

TEST(SphParticleRates, CorrectedGradientOfRigidRotationHasNoStrainRate) {
  BlockRates rates;
  const Eigen::Vector3d omega(2.0e3, -1.5e3, 0.7e3);  // rad/s
  Eigen::Matrix3d W;  // v = omega x x = W x
  W << 0.0, -omega.z(), omega.y(), omega.z(), 0.0, -omega.x(), -omega.y(), omega.x(), 0.0;
  set_linear_velocity(rates, W, kOffset);
  rates.velocity_gradient(PairForm::Corrected);
  for (std::size_t a = 0; a < rates.size(); ++a) {
    const Eigen::Matrix3d L = rates.gradient_of(a);
    const Eigen::Matrix3d D = 0.5 * (L + L.transpose());
    ASSERT_LT(D.norm(), 1e-10 * omega.norm()) << "particle " << a;
    ASSERT_LT((L - W).norm(), 1e-10 * omega.norm()) << "particle " << a;
  }
}

// A fluid sliding along a solid (explosion products along the bore of decks/ring_2x1.toml): the lower
// half of the block is a solid at rest, the upper half a fluid moving at 100 m/s along x. A solid's
// velocity gradient leaves out the fluid (KinematicsInput::solid), so the solid does not deform at
// all; with every neighbour counted, the solid's top layers would be sheared at about 100 m/s over a
// kernel, 4e4 1/s, and yield. The fluid still sees the solid: its shear at the interface is there.
TEST(SphParticleRates, FluidSlidingAlongASolidDoesNotShearIt) {
  BlockRates rates;
  rates.solid.assign(rates.size(), 0);
  for (int k = 0; k < kN; ++k)
    for (int j = 0; j < kN; ++j)
      for (int i = 0; i < kN; ++i) {
        const int a = rates.block.index(i, j, k);
        rates.solid[a] = k < kN / 2;
        if (k >= kN / 2) rates.velocity[3 * a] = 100.0;
      }
  const int top_solid = rates.block.index(5, 5, kN / 2 - 1), bottom_fluid = rates.block.index(5, 5, kN / 2);
  for (const PairForm form : {PairForm::Corrected, PairForm::Plain}) {
    rates.velocity_gradient(form);
    for (std::size_t a = 0; a < rates.size(); ++a)
      if (rates.solid[a]) {
        ASSERT_EQ(rates.gradient_of(a).norm(), 0.0) << "solid particle " << a;
      }
    EXPECT_GT(std::abs(rates.gradient_of(bottom_fluid)(0, 2)), 1e4);
  }
  const std::vector<std::uint8_t> mask = rates.solid;
  rates.solid.clear();
  rates.velocity_gradient(PairForm::Corrected);
  EXPECT_GT(std::abs(rates.gradient_of(top_solid)(0, 2)), 1e4);  // the shear the mask keeps out
  // A linear field: the solid at the interface, left with its own neighbours only, is exact as at a
  // free surface.
  rates.solid = mask;
  set_linear_velocity(rates, kA, kOffset);
  rates.velocity_gradient(PairForm::Corrected);
  for (std::size_t a = 0; a < rates.size(); ++a)
    ASSERT_LT((rates.gradient_of(a) - kA).norm(), 1e-10 * kA.norm()) << "particle " << a;
}

// A uniform stress has zero divergence: the pair forces cancel at a particle whose neighbours are
// all present (plain form: at least 2h deep) and, for the corrected form, whose neighbours' B are all
// the interior value too (at least 4 layers deep). The surface particles are pulled or pushed.
TEST(SphParticleRates, UniformStressExertsNoForceInside) {
  for (const PairForm form : {PairForm::Plain, PairForm::Corrected}) {
    BlockRates rates;
    rates.velocity_gradient(form);
    const std::vector<double> s_one = {1.2e8, -0.5e8, -0.7e8, 0.3e8, -0.9e8, 0.4e8};
    std::vector<double> s, p(rates.size(), -2.5e8);
    for (std::size_t a = 0; a < rates.size(); ++a) s.insert(s.end(), s_one.begin(), s_one.end());
    rates.set_stress(form, s, p);
    rates.forces(form);
    double surface = 0.0;
    for (std::size_t a = 0; a < rates.size(); ++a)
      surface = std::max(surface, std::hypot(rates.acceleration[3 * a], rates.acceleration[3 * a + 1],
                                             rates.acceleration[3 * a + 2]));
    ASSERT_GT(surface, 1e6);
    const int min_depth = form == PairForm::Plain ? 3 : 4;
    int inside = 0;
    for (std::size_t a = 0; a < rates.size(); ++a) {
      if (rates.block.depth(a) < min_depth) continue;
      ++inside;
      for (int c = 0; c < 3; ++c)
        EXPECT_NEAR(rates.acceleration[3 * a + c], 0.0, 1e-10 * surface) << "form " << int(form) << " particle " << a;
    }
    EXPECT_GT(inside, 0);
  }
}

// The fluid form (3.3.9) pairs (sigma_b - sigma_a): a uniform stress gives no force at all, even at
// the surface.
TEST(SphParticleRates, FluidFormFeelsNoUniformStressAnywhere) {
  BlockRates rates;
  rates.velocity_gradient(PairForm::Fluid);
  const std::vector<double> s(6 * rates.size(), 0.0);
  const std::vector<double> p(rates.size(), 3e8);
  rates.set_stress(PairForm::Fluid, s, p);
  rates.forces(PairForm::Fluid);
  // Scale: what one particle's neighbours would push with, p / (rho h).
  const double scale = 3e8 / (kRho * kH);
  for (std::size_t a = 0; a < 3 * rates.size(); ++a) ASSERT_NEAR(rates.acceleration[a], 0.0, 1e-12 * scale);
}

double total_force_ratio(const BlockRates& rates) {
  Eigen::Vector3d total = Eigen::Vector3d::Zero();
  double magnitude = 0.0;
  for (std::size_t a = 0; a < rates.size(); ++a) {
    const Eigen::Vector3d f = rates.block.mass[a] *
                              Eigen::Vector3d(rates.acceleration[3 * a], rates.acceleration[3 * a + 1], rates.acceleration[3 * a + 2]);
    total += f;
    magnitude += f.norm();
  }
  EXPECT_GT(magnitude, 0.0);
  return total.norm() / magnitude;
}

// Powers of the semi-discrete system: kinetic sum_a m_a v_a . a_a, internal (stress)
// sum_a m_a sigma_a : L_a / rho_a, viscous heating sum_a m_a de_a/dt. Each with sum_a |term_a|.
struct Powers {
  double kinetic = 0.0, internal = 0.0, heating = 0.0, scale = 0.0;
};
Powers powers(const BlockRates& rates, const RandomState& state) {
  Powers w;
  for (std::size_t a = 0; a < rates.size(); ++a) {
    const double m = rates.block.mass[a];
    const Eigen::Vector3d v(rates.velocity[3 * a], rates.velocity[3 * a + 1], rates.velocity[3 * a + 2]);
    const Eigen::Vector3d acc(rates.acceleration[3 * a], rates.acceleration[3 * a + 1], rates.acceleration[3 * a + 2]);
    const double kin = m * v.dot(acc);
    const double internal =
        state.s.empty() ? 0.0
                        : m * (full_stress(&state.s[6 * a], state.p[a]).cwiseProduct(rates.gradient_of(a))).sum() /
                              rates.block.density[a];
    const double heat = m * rates.heating[a];
    w.kinetic += kin;
    w.internal += internal;
    w.heating += heat;
    w.scale += std::abs(kin) + std::abs(internal) + std::abs(heat);
  }
  return w;
}

TEST(SphParticleRates, PairForcesConserveMomentumAndEnergy) {
  for (const PairForm form : {PairForm::Plain, PairForm::Corrected}) {
    BlockRates rates;
    const RandomState state = randomise(rates, 17u + static_cast<unsigned>(form));
    rates.velocity_gradient(form);
    rates.set_stress(form, state.s, state.p);
    rates.forces(form);
    EXPECT_LT(total_force_ratio(rates), 1e-12) << "form " << int(form);
    const Powers w = powers(rates, state);
    ASSERT_GT(std::abs(w.kinetic), 1e-3 * w.scale);  // a real test: the powers are not both ~0
    EXPECT_LT(std::abs(w.kinetic + w.internal), 1e-10 * w.scale)
        << "form " << int(form) << ": kinetic " << w.kinetic << " internal " << w.internal;
    EXPECT_EQ(w.heating, 0.0);
  }
}

TEST(SphParticleRates, ViscosityConservesMomentumAndHeatsByItsWork) {
  for (const PairForm form : {PairForm::Plain, PairForm::Corrected}) {
    // Viscosity alone: its power is the whole kinetic power, and the heating balances it.
    {
      BlockRates rates;
      rates.viscosity = {1.0, 2.0, 0.01};
      RandomState state = randomise(rates, 5u);
      state.s.clear();
      rates.velocity_gradient(form);  // pair_stress stays zero
      rates.forces(form);
      EXPECT_LT(total_force_ratio(rates), 1e-12) << "form " << int(form);
      const Powers w = powers(rates, state);
      EXPECT_LT(w.kinetic, 0.0);  // viscosity dissipates
      EXPECT_GT(w.heating, 0.0);
      EXPECT_LT(std::abs(w.kinetic + w.heating), 1e-10 * w.scale) << "form " << int(form);
    }
    // Viscosity and stress: kinetic + internal + heating = 0.
    {
      BlockRates rates;
      rates.viscosity = {1.0, 2.0, 0.01};
      const RandomState state = randomise(rates, 6u);
      rates.velocity_gradient(form);
      rates.set_stress(form, state.s, state.p);
      rates.forces(form);
      EXPECT_LT(total_force_ratio(rates), 1e-12) << "form " << int(form);
      const Powers w = powers(rates, state);
      EXPECT_GT(w.heating, 1e-3 * w.scale);
      EXPECT_LT(std::abs(w.kinetic + w.internal + w.heating), 1e-10 * w.scale) << "form " << int(form);
    }
  }
}

}  // namespace

namespace {

// A particle whose neighbours all lie on one line (a chain): its moment matrix has rank one. The
// clamped inverse keeps the gradient along the chain exact and bounded across it, instead of the
// isotropic 3x overestimate or an unbounded inverse.
TEST(SphParticleRates, ChainKeepsTheGradientAlongItExact) {
  const int n = 9;
  std::vector<double> x(3 * n, 0.0), v(3 * n, 0.0), m(n, 1e-3), h(n, 1.3e-3), rho(n, 1000.0);
  for (int i = 0; i < n; ++i) {
    x[3 * i] = 1e-3 * i;
    v[3 * i] = 250.0 * x[3 * i];        // dv_x/dx = 250 1/s
    v[3 * i + 1] = -40.0 * x[3 * i];    // dv_y/dx = -40 1/s
  }
  hvi::sph::NeighbourList list;
  hvi::sph::build_neighbour_list(x, h, {}, n, 2.0, 0.0, list);
  hvi::sph::KinematicsInput in;
  in.position = x;
  in.velocity = v;
  in.mass = m;
  in.smoothing_length = h;
  in.density = rho;
  in.n_owned = n;
  in.list = &list;
  std::vector<double> L(9 * n), B(6 * n), scratch(15 * n);
  hvi::sph::calc_velocity_gradient_for_particles(hvi::deck::KernelKind::CubicSpline, PairForm::Corrected, in,
                                                 {L, B, scratch});
  const int middle = n / 2;
  EXPECT_NEAR(L[9 * middle + 0], 250.0, 1e-9);   // L_xx
  EXPECT_NEAR(L[9 * middle + 3], -40.0, 1e-9);   // L_yx
  for (int c : {1, 2, 4, 5, 7, 8}) EXPECT_EQ(L[9 * middle + c], 0.0) << c;  // nothing across the chain
}

TEST(SphViscositySwitch, ForceLoopScalesEachPairsViscosityByTheMeanFactor) {
  // Viscosity alone (no stress): with f = 1/2 on every particle each pair's viscosity, and so every
  // acceleration and heating rate, is half the unswitched one; with f = 0 there is none.
  BlockRates plain;
  plain.viscosity = {1.0, 2.0, 0.01};
  randomise(plain, 7u);
  plain.velocity_gradient(PairForm::Corrected);
  BlockRates half = plain, none = plain;
  plain.forces(PairForm::Corrected);
  half.switch_factor.assign(half.size(), 0.5);
  half.forces(PairForm::Corrected);
  none.switch_factor.assign(none.size(), 0.0);
  none.forces(PairForm::Corrected);
  double largest = 0.0;
  for (std::size_t k = 0; k < 3 * plain.size(); ++k) {
    largest = std::max(largest, std::abs(plain.acceleration[k]));
    EXPECT_NEAR(half.acceleration[k], 0.5 * plain.acceleration[k], 1e-12 * std::abs(plain.acceleration[k]) + 1e-300);
    EXPECT_EQ(none.acceleration[k], 0.0);
  }
  EXPECT_GT(largest, 0.0) << "the random velocities must bring pairs together";
  for (std::size_t a = 0; a < plain.size(); ++a) EXPECT_NEAR(half.heating[a], 0.5 * plain.heating[a], 1e-12 * plain.heating[a]);
}

TEST(SphViscositySwitch, BalsaraFactorIsOneInCompressionAndSmallInShearAndRotation) {
  // c/h = 1e7 /s: the floor 1e-4 c/h is 1e3 /s, against rates of 1e5 /s.
  const double c = 5000.0, h = 5e-4;
  const double compression[9] = {-1e5, 0, 0, 0, -1e5, 0, 0, 0, -1e5};  // div -3e5, curl 0
  EXPECT_NEAR(hvi::sph::balsara_switch(compression, c, h), 3e5 / (3e5 + 1e3), 1e-12);
  const double simple_shear[9] = {0, 1e5, 0, 0, 0, 0, 0, 0, 0};  // dv_x/dy: div 0, |curl| 1e5
  EXPECT_EQ(hvi::sph::balsara_switch(simple_shear, c, h), 0.0);
  const double spin[9] = {0, -1e5, 0, 1e5, 0, 0, 0, 0, 0};  // rigid rotation about z
  EXPECT_EQ(hvi::sph::balsara_switch(spin, c, h), 0.0);
  // A planar shock with a shear of the same rate: div = curl, f = 1/2 (less the floor).
  const double sheared_shock[9] = {-1e5, 1e5, 0, 0, 0, 0, 0, 0, 0};
  EXPECT_NEAR(hvi::sph::balsara_switch(sheared_shock, c, h), 1e5 / (2e5 + 1e3), 1e-12);
}

}  // namespace

#include "hvi/sph/pair_activity.hpp"
#include "hvi/sph/pair_work.hpp"

namespace {

// The compatible energy (pair_work.hpp): over a half kick of length tau at mean velocities vbar, the
// pair work the particles take is minus the power of their pair forces at vbar, tau sum_a m_a a_a .
// vbar_a, for any vbar and any pair activity; at vbar = the force loop's velocity each particle's
// share is its own stress power sigma_a : L_a / rho_a plus its viscous heating.
struct KickWork {
  std::vector<double> kick_velocity, first, second;
};
KickWork pair_work(BlockRates& rates, PairForm form, const std::vector<double>& viscosity,
                   const std::vector<double>& gradient, const std::vector<std::uint8_t>& active, double tau1,
                   double tau2, unsigned seed) {
  const std::size_t n = rates.size();
  KickWork w;
  w.kick_velocity.resize(6 * n);
  std::mt19937 gen(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  for (auto& v : w.kick_velocity) v = 40.0 * u(gen);
  w.first.assign(n, 0.0);
  w.second.assign(n, 0.0);
  hvi::sph::PairWorkInput in;
  in.kinematics = rates.kinematics();
  in.kinematics.pair_active = active;
  in.pair_stress = rates.pair_stress;
  in.pair_viscosity = viscosity;
  in.pair_gradient = gradient;
  in.kick_velocity = w.kick_velocity;
  hvi::sph::calc_pair_work_for_particles(form, in, tau1, tau2, {w.first, w.second});
  return w;
}

TEST(SphPairWork, IsMinusThePairForcesPowerAtTheKickVelocities) {
  for (const PairForm form : {PairForm::Plain, PairForm::Corrected})
    for (const bool one_sided : {false, true}) {
      BlockRates rates;
      rates.viscosity = {1.0, 2.0, 0.01};
      const RandomState state = randomise(rates, 23u);
      std::vector<std::uint8_t> active;
      if (one_sided) {
        // Every third pair acts through one side only, every seventh not at all (failed particles).
        for (std::size_t k = 0; k < rates.list.neighbours.size(); ++k)
          active.push_back(k % 7 == 0 ? hvi::sph::kPairCut
                                      : k % 3 == 0 ? hvi::sph::kPairSideA
                                                   : k % 3 == 1 ? hvi::sph::kPairSideB : hvi::sph::kPairFull);
      }
      hvi::sph::KinematicsInput kin = rates.kinematics();
      kin.pair_active = active;
      hvi::sph::calc_velocity_gradient_for_particles(KernelKind::CubicSpline, form, kin, {rates.L, rates.B, rates.scratch});
      rates.set_stress(form, state.s, state.p);
      std::vector<double> viscosity(rates.list.neighbours.size()), gradient(viscosity.size());
      hvi::sph::ForceInput in{kin, rates.sound_speed, rates.pair_stress, rates.viscosity, {}};
      hvi::sph::ForceOutput out{rates.acceleration, rates.heating, rates.signal, viscosity, gradient};
      hvi::sph::calc_forces_for_particles(KernelKind::CubicSpline, form, in, out);
      const double tau1 = 3e-8, tau2 = 5e-8;
      const KickWork w = pair_work(rates, form, viscosity, gradient, active, tau1, tau2, 31u);
      double work1 = 0.0, work2 = 0.0, power1 = 0.0, power2 = 0.0, scale = 0.0;
      for (std::size_t a = 0; a < rates.size(); ++a) {
        const double m = rates.block.mass[a];
        work1 += m * w.first[a];
        work2 += m * w.second[a];
        for (int c = 0; c < 3; ++c) {
          power1 += m * rates.acceleration[3 * a + c] * w.kick_velocity[6 * a + c];
          power2 += m * rates.acceleration[3 * a + c] * w.kick_velocity[6 * a + 3 + c];
          scale += std::abs(m * rates.acceleration[3 * a + c]) * 40.0 * (tau1 + tau2);
        }
      }
      // Random kick velocities make the net power a random-walk sum, 1e-3 to 1e-2 of `scale` (which
      // of the pairs the one-sided pattern hits depends on the list's order): far above the 1e-12
      // the checks below ask for.
      ASSERT_GT(std::abs(power1 * tau1), 1e-4 * scale);
      EXPECT_LT(std::abs(work1 + tau1 * power1), 1e-12 * scale) << "form " << int(form) << " one-sided " << one_sided;
      EXPECT_LT(std::abs(work2 + tau2 * power2), 1e-12 * scale) << "form " << int(form) << " one-sided " << one_sided;
    }
}

TEST(SphPairWork, EachParticleTakesItsStressPowerAndViscousHeatingAtTheForceLoopsVelocity) {
  for (const PairForm form : {PairForm::Plain, PairForm::Corrected}) {
    BlockRates rates;
    rates.viscosity = {1.0, 2.0, 0.01};
    const RandomState state = randomise(rates, 29u);
    rates.velocity_gradient(form);
    rates.set_stress(form, state.s, state.p);
    std::vector<double> viscosity(rates.list.neighbours.size()), gradient(viscosity.size());
    hvi::sph::ForceInput in{rates.kinematics(), rates.sound_speed, rates.pair_stress, rates.viscosity, {}};
    hvi::sph::calc_forces_for_particles(KernelKind::CubicSpline, form, in,
                                        {rates.acceleration, rates.heating, rates.signal, viscosity, gradient});
    KickWork w = pair_work(rates, form, viscosity, gradient, {}, 1.0, 1.0, 1u);
    // Both halves at the force loop's velocity.
    for (std::size_t a = 0; a < rates.size(); ++a)
      for (int c = 0; c < 3; ++c) w.kick_velocity[6 * a + c] = w.kick_velocity[6 * a + 3 + c] = rates.velocity[3 * a + c];
    hvi::sph::PairWorkInput pin;
    pin.kinematics = rates.kinematics();
    pin.pair_stress = rates.pair_stress;
    pin.pair_viscosity = viscosity;
    pin.pair_gradient = gradient;
    pin.kick_velocity = w.kick_velocity;
    const double tau = 4e-8;
    hvi::sph::calc_pair_work_for_particles(form, pin, tau, tau, {w.first, w.second});
    double worst = 0.0, largest = 0.0;
    for (std::size_t a = 0; a < rates.size(); ++a) {
      const double stress_power =
          (full_stress(&state.s[6 * a], state.p[a]).cwiseProduct(rates.gradient_of(a))).sum() / rates.block.density[a];
      const double expected = tau * (stress_power + rates.heating[a]);
      worst = std::max({worst, std::abs(w.first[a] - expected), std::abs(w.second[a] - expected)});
      largest = std::max(largest, std::abs(expected));
    }
    ASSERT_GT(largest, 0.0);
    EXPECT_LT(worst, 1e-10 * largest) << "form " << int(form);
  }
}

}  // namespace
