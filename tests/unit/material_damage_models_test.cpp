// The damage models of thesis 4.1.2 against their closed forms. accumulate_damage is driven with a
// stress state, rate and temperature held over many small plastic increments; a pure-shear path through
// update_material_point (perfect plasticity) checks the models as the solver calls them.
#include <gtest/gtest.h>

#include <Eigen/Dense>
#include <array>
#include <cmath>
#include <numbers>

#include "hvi/material/damage.hpp"
#include "hvi/material/material_point.hpp"

namespace {

using hvi::deck::DamageKind;
using hvi::deck::DamageParams;
using hvi::deck::StrengthKind;
using hvi::material::accumulate_damage;
using hvi::material::DamageInput;
using hvi::material::DamageState;
using hvi::material::MaterialModel;
using hvi::material::Voigt6;

constexpr double kE = 210e9, kNu = 0.3;

// A steel with the given damage model (linear hardening; the flow stress itself is an input here).
MaterialModel steel(const DamageParams& damage) {
  MaterialModel m;
  m.rho0 = 7800.0;
  m.youngs_modulus = kE;
  m.poisson_ratio = kNu;
  m.shear_modulus = kE / (2.0 * (1.0 + kNu));
  m.eos.rho0 = m.rho0;
  m.eos.params.bulk_modulus = kE / (3.0 * (1.0 - 2.0 * kNu));
  m.strength.kind = StrengthKind::LinearHardening;
  m.strength.yield_stress = 1e9;
  m.damage = damage;
  return m;
}

// Uniaxial tension scaled to von Mises stress sigma_eq (Lode parameter 1) under pressure
// p = -eta sigma_eq: triaxiality eta. eta = 1/3 is the uniaxial tension test itself.
DamageInput tension(double sigma_eq, double eta) {
  DamageInput in;
  in.stress_dev = {2.0 / 3.0 * sigma_eq, -sigma_eq / 3.0, -sigma_eq / 3.0, 0, 0, 0};
  in.pressure = -eta * sigma_eq;
  in.flow_stress = sigma_eq;
  in.plastic_strain_rate = 1.0;
  in.temperature = 293.0;
  return in;
}

Eigen::Matrix3d rotation() {
  return (Eigen::AngleAxisd(0.7, Eigen::Vector3d(1, 2, 3).normalized()) *
          Eigen::AngleAxisd(-0.4, Eigen::Vector3d(0, 1, -1).normalized()))
      .toRotationMatrix();
}

// The Cauchy stress R diag(principal) R^T (a general frame) as deviator and pressure.
DamageInput principal_stress(double s1, double s2, double s3) {
  const Eigen::Matrix3d R = rotation();
  const Eigen::Matrix3d sigma = R * Eigen::Vector3d(s1, s2, s3).asDiagonal() * R.transpose();
  DamageInput in;
  in.pressure = -sigma.trace() / 3.0;
  const Eigen::Matrix3d s = sigma + in.pressure * Eigen::Matrix3d::Identity();
  in.stress_dev = {s(0, 0), s(1, 1), s(2, 2), s(1, 2), s(0, 2), s(0, 1)};
  in.flow_stress = std::sqrt(1.5 * (s.array() * s.array()).sum());
  in.plastic_strain_rate = 1.0;
  in.temperature = 293.0;
  return in;
}

// `steps` equal plastic increments from eps_p = `from` to `to`, the rest of `in` held.
void strain(const MaterialModel& m, DamageInput in, double from, double to, int steps, DamageState& state) {
  const double d = (to - from) / steps;
  for (int i = 0; i < steps; ++i) {
    in.plastic_increment = d;
    in.plastic_strain = from + (i + 1) * d;
    accumulate_damage(m, in, state);
  }
}

DamageState strained(const MaterialModel& m, const DamageInput& in, double total, int steps) {
  DamageState state;
  strain(m, in, 0.0, total, steps, state);
  return state;
}

// ---------------------------------------------------------------- Johnson-Cook (4.1.15)

DamageParams ring_fit_jc() {  // thesis Table 6.3, ring fit
  DamageParams p;
  p.kind = DamageKind::JohnsonCook;
  p.D1 = 0.05, p.D2 = 0.8, p.D3 = -0.44, p.D4 = -0.046, p.D5 = -2.9;
  return p;
}

// eps_f = (0.05 + 0.8 exp(-0.44/3)) (1 - 0.046 ln 1000) (1 - 2.9 * 0.1)
//       = 0.740865 * 0.682243 * 0.71 = 0.358870 at eta = 1/3, rate* = 1000, T* = 0.1:
// D = eps_p / eps_f.
const double kRingFitFailureStrain =
    (0.05 + 0.8 * std::exp(-0.44 / 3.0)) * (1.0 - 0.046 * std::log(1000.0)) * (1.0 - 2.9 * 0.1);

TEST(DamageJohnsonCook, DamageIsPlasticStrainOverFailureStrain) {
  DamageParams p = ring_fit_jc();
  p.strain_rate_ref = 1.0, p.T_room = 293.0, p.T_melt = 1793.0;
  DamageInput in = tension(1e9, 1.0 / 3.0);
  in.plastic_strain_rate = 1e3;
  in.temperature = 443.0;  // T* = 150 / 1500 = 0.1
  const DamageState state = strained(steel(p), in, 0.2, 1000);
  EXPECT_NEAR(kRingFitFailureStrain, 0.358870, 1e-6);
  EXPECT_NEAR(state.damage, 0.2 / kRingFitFailureStrain, 1e-9);
}

// Without [damage] references the strength law's are used; a law without a room temperature takes
// the material's [thermal] room_temperature.
TEST(DamageJohnsonCook, ReferencesComeFromTheStrengthLaw) {
  MaterialModel m = steel(ring_fit_jc());
  m.strength.kind = StrengthKind::JohnsonCook;
  m.strength.strain_rate_ref = 1e-3, m.strength.T_room = 300.0, m.strength.T_melt = 1800.0;
  DamageInput in = tension(1e9, 1.0 / 3.0);
  in.plastic_strain_rate = 1.0;  // rate* = 1000
  in.temperature = 450.0;        // T* = 0.1
  EXPECT_NEAR(strained(m, in, 0.2, 1000).damage, 0.2 / kRingFitFailureStrain, 1e-9);

  m.strength.kind = StrengthKind::LinearHardening;
  m.damage.strain_rate_ref = 1e-3, m.damage.T_melt = 1750.0;
  m.thermal.room_temperature = 250.0;
  in.temperature = 400.0;  // T* = 150 / 1500
  EXPECT_NEAR(strained(m, in, 0.2, 1000).damage, 0.2 / kRingFitFailureStrain, 1e-9);

  // Cowper-Symonds has temperatures but no reference rate: rate* = rate / (1/s).
  MaterialModel cs = steel(ring_fit_jc());
  cs.strength.kind = StrengthKind::CowperSymonds;
  cs.strength.T_room = 300.0, cs.strength.T_melt = 1800.0;
  in.plastic_strain_rate = 1e3;
  in.temperature = 450.0;
  EXPECT_NEAR(strained(cs, in, 0.2, 1000).damage, 0.2 / kRingFitFailureStrain, 1e-9);
}

// Below the reference rate the rate term stays at 1 (ln rate* floored at 0); at room temperature
// and below T* = 0.
TEST(DamageJohnsonCook, NoRateTermBelowTheReferenceRate) {
  DamageParams p = ring_fit_jc();
  p.D4 = 0.5, p.strain_rate_ref = 1.0, p.T_room = 293.0, p.T_melt = 1793.0;
  DamageInput in = tension(1e9, 0.0);
  in.plastic_strain_rate = 1e-2;
  in.temperature = 200.0;
  EXPECT_NEAR(strained(steel(p), in, 0.3, 300).damage, 0.3 / (0.05 + 0.8), 1e-12);
}

// A failure strain <= 0 (here 1 + D5 T* = 1 - 2.9 * 0.5 < 0) means no ductility: D_c at once.
TEST(DamageJohnsonCook, NonPositiveFailureStrainFailsAtOnce) {
  DamageParams p = ring_fit_jc();
  p.strain_rate_ref = 1.0, p.T_room = 293.0, p.T_melt = 1793.0;
  DamageInput in = tension(1e9, 0.0);
  in.temperature = 1043.0;
  const DamageState state = strained(steel(p), in, 1e-6, 1);
  EXPECT_EQ(state.damage, 1.0);
  EXPECT_TRUE(hvi::material::damage_failed(p, state, 0.0));
}

// minimum_failure_strain bounds eps_f from below (LS-DYNA's EFMIN), after every factor: the
// 6061-T6 fit of Johnson & Holmquist (D1 -0.77, D2 1.45, D3 -0.47) has eps_f = -0.77 + 1.45
// exp(-0.94) = -0.2033 at eta = 2, which without the bound fails at the first increment; with the
// bound 0.2, 0.05 of plastic strain is D = 0.25. Where eps_f is above the bound (eta = 0:
// eps_f = 0.68) the bound changes nothing.
TEST(DamageJohnsonCook, MinimumFailureStrainBoundsTheFit) {
  DamageParams p;
  p.kind = DamageKind::JohnsonCook;
  p.D1 = -0.77, p.D2 = 1.45, p.D3 = -0.47;
  EXPECT_EQ(strained(steel(p), tension(1e9, 2.0), 1e-6, 1).damage, 1.0);
  p.minimum_failure_strain = 0.2;
  EXPECT_NEAR(strained(steel(p), tension(1e9, 2.0), 0.05, 100).damage, 0.25, 1e-12);
  EXPECT_NEAR(strained(steel(p), tension(1e9, 0.0), 0.05, 100).damage, 0.05 / 0.68, 1e-12);
}

// ---------------------------------------------------------------- crack-band regularisation

// eps_f(h) = eps_loc + (eps_f - eps_loc) h_ref / h. A constant JC failure strain 0.5 (D2 = 0), fitted
// at h_ref = 1 mm, localising at 0.1: an element of 0.5 mm fails at 0.1 + 0.4 * 2 = 0.9, one of 2 mm
// at 0.1 + 0.4 / 2 = 0.3; at 1 mm and for a point without a size (0) the fit holds as it is.
TEST(DamageRegularisation, CrackBandScalesTheStrainAfterLocalisation) {
  DamageParams p;
  p.kind = DamageKind::JohnsonCook;
  p.D1 = 0.5;
  p.regularisation_length = 1e-3, p.localisation_strain = 0.1;
  const auto damage_at = [&](double size) {
    DamageInput in = tension(1e9, 1.0 / 3.0);
    in.size = size;
    return strained(steel(p), in, 0.05, 10).damage;
  };
  EXPECT_NEAR(damage_at(0.5e-3), 0.05 / 0.9, 1e-14);
  EXPECT_NEAR(damage_at(2e-3), 0.05 / 0.3, 1e-14);
  EXPECT_NEAR(damage_at(1e-3), 0.05 / 0.5, 1e-14);
  EXPECT_NEAR(damage_at(0.0), 0.05 / 0.5, 1e-14);
  // A failure strain at or below the localisation strain does not localise first: unscaled.
  p.localisation_strain = 0.6;
  EXPECT_NEAR(damage_at(0.5e-3), 0.05 / 0.5, 1e-14);
  // Without regularisation_length the size changes nothing.
  p.regularisation_length = 0.0, p.localisation_strain = 0.0;
  EXPECT_NEAR(damage_at(0.5e-3), 0.05 / 0.5, 1e-14);
}

// The bound of the 6061-T6 fit (0.2 at eta = 2, see above) is the fit's own, so it is scaled too:
// at h = h_ref / 2 with eps_loc = 0.1, eps_f = 0.1 + 0.1 * 2 = 0.3.
TEST(DamageRegularisation, AppliesAfterTheMinimumFailureStrain) {
  DamageParams p;
  p.kind = DamageKind::JohnsonCook;
  p.D1 = -0.77, p.D2 = 1.45, p.D3 = -0.47;
  p.minimum_failure_strain = 0.2;
  p.regularisation_length = 0.4e-3, p.localisation_strain = 0.1;
  DamageInput in = tension(1e9, 2.0);
  in.size = 0.2e-3;
  EXPECT_NEAR(strained(steel(p), in, 0.05, 100).damage, 0.05 / 0.3, 1e-12);
}

// No deviator (sigma_eq = 0) under hydrostatic tension: eta is limited (here to 100) instead of
// dividing by zero, giving the smallest failure strain D1 + D2 exp(100 D3).
TEST(DamageJohnsonCook, HydrostaticTensionHasAFiniteFailureStrain) {
  DamageParams p = ring_fit_jc();
  p.D4 = p.D5 = 0.0;
  DamageInput in;
  in.pressure = -1e8;
  in.plastic_strain_rate = 1.0;
  const DamageState state = strained(steel(p), in, 0.01, 10);
  EXPECT_NEAR(state.damage, 0.01 / (0.05 + 0.8 * std::exp(-44.0)), 1e-12);
}

// ---------------------------------------------------------------- Lemaitre (4.1.16-17)

// Ring fit of Table 6.3: D_c 0.35, S 60 MPa, t 0.75. At sigma_eq = 1.2 GPa, eta = 1/3, nu = 0.3
// the bracket of 4.1.17 is 2/3 1.3 + 3 0.4 / 9 = 1, so dD/d eps_p = K (1 - D)^(-2t) with
// K = (sigma^2 / (2 E S))^t = (1.44e18 / 2.52e19)^0.75 = 0.116875, and
// (1 - D)^(2t+1) = 1 - (2t + 1) K eps_p.
TEST(DamageLemaitre, ConstantStressFollowsTheClosedForm) {
  DamageParams p;
  p.kind = DamageKind::Lemaitre;
  p.critical_damage = 0.35, p.S = 60e6, p.t = 0.75;
  const MaterialModel m = steel(p);
  const DamageInput in = tension(1.2e9, 1.0 / 3.0);
  const double K = std::pow(1.44e18 / (2.0 * kE * 60e6), 0.75);
  ASSERT_NEAR(K, 0.116875, 1e-6);
  const auto closed_form = [&](double eps) { return 1.0 - std::pow(1.0 - 2.5 * K * eps, 0.4); };
  DamageState state;
  double eps = 0.0;
  for (const double next : {0.5, 1.0, 2.0}) {
    strain(m, in, eps, next, 400, state);
    eps = next;
    EXPECT_NEAR(state.damage, closed_form(eps), 1e-12) << "eps_p " << eps;
  }
  // One large increment lands on the same curve (the increment is integrated exactly).
  EXPECT_NEAR(strained(m, in, 2.0, 1).damage, closed_form(2.0), 1e-12);
  // D reaches D_c = 0.35 at eps_p = (1 - 0.65^2.5) / (2.5 K) = 2.25667; it is held there: failure.
  const double eps_c = (1.0 - std::pow(0.65, 2.5)) / (2.5 * K);
  EXPECT_NEAR(eps_c, 2.25667, 1e-5);
  strain(m, in, eps, 0.999 * eps_c, 100, state);
  EXPECT_LT(state.damage, 0.35);
  EXPECT_FALSE(hvi::material::damage_failed(p, state, 0.0));
  strain(m, in, 0.999 * eps_c, 1.001 * eps_c, 10, state);
  EXPECT_EQ(state.damage, 0.35);
  EXPECT_TRUE(hvi::material::damage_failed(p, state, 0.0));
}

// The triaxiality term 3 (1 - 2 nu) eta^2 of 4.1.17: at eta = 1 (nu = 0.3) the bracket is
// 2.6/3 + 1.2 = 2.066667.
TEST(DamageLemaitre, TriaxialityRaisesTheEnergyReleaseRate) {
  DamageParams p;
  p.kind = DamageKind::Lemaitre;
  p.S = 60e6, p.t = 1.0;
  const double sigma = 1e9, bracket = 2.6 / 3.0 + 1.2;
  const double K = sigma * sigma * bracket / (2.0 * kE * 60e6);  // t = 1: (1 - D)^3 = 1 - 3 K eps
  EXPECT_NEAR(strained(steel(p), tension(sigma, 1.0), 0.1, 100).damage,
              1.0 - std::cbrt(1.0 - 3.0 * K * 0.1), 1e-12);
}

// ---------------------------------------------------------------- Rittel (4.1.18-21)

// Ring fit of Table 6.3: alpha = 0.06, W_frac = 250 MPa (J/m^3), at a flow stress of 880 MPa:
// W = 880 MPa eps_p, W_crit = 52.8 MPa, D = 0 up to alpha and (W - W_crit) / (W_frac - W_crit) beyond.
// The increments (0.007) do not land on alpha.
TEST(DamageRittel, DamageIsLinearInThePlasticWork) {
  DamageParams p;
  p.kind = DamageKind::Rittel;
  p.critical_strain = 0.06, p.fracture_energy = 250e6;
  const MaterialModel m = steel(p);
  const DamageInput in = tension(880e6, 1.0 / 3.0);
  DamageState state;
  strain(m, in, 0.0, 0.056, 8, state);
  EXPECT_EQ(state.damage, 0.0);
  EXPECT_LT(state.critical_work, 0.0);  // not reached yet
  strain(m, in, 0.056, 0.105, 7, state);
  EXPECT_NEAR(state.critical_work, 52.8e6, 1e-6);
  EXPECT_NEAR(state.plastic_work, 880e6 * 0.105, 1e-6);
  EXPECT_NEAR(state.damage, (880e6 * 0.105 - 52.8e6) / (250e6 - 52.8e6), 1e-12);
  strain(m, in, 0.105, 0.28, 25, state);  // W_frac at eps_p = 0.2841
  EXPECT_NEAR(state.damage, (880e6 * 0.28 - 52.8e6) / (250e6 - 52.8e6), 1e-12);
  strain(m, in, 0.28, 0.29, 1, state);
  EXPECT_EQ(state.damage, 1.0);
}

// With a hardening flow stress sigma = 500 MPa + 2 GPa eps_p (the mean of each increment given),
// W = 500e6 eps + 1e9 eps^2 exactly, W_crit = W(alpha).
TEST(DamageRittel, HardeningFlowStressAccumulatesItsWork) {
  DamageParams p;
  p.kind = DamageKind::Rittel;
  p.critical_strain = 0.06, p.fracture_energy = 400e6;
  const MaterialModel m = steel(p);
  DamageInput in = tension(500e6, 1.0 / 3.0);
  DamageState state;
  const double d = 0.002;
  for (int i = 0; i < 100; ++i) {
    in.plastic_increment = d;
    in.plastic_strain = (i + 1) * d;
    in.flow_stress = 500e6 + 2e9 * (i + 0.5) * d;
    accumulate_damage(m, in, state);
  }
  const auto W = [](double eps) { return 500e6 * eps + 1e9 * eps * eps; };
  EXPECT_NEAR(state.plastic_work, W(0.2), 1e-6);
  EXPECT_NEAR(state.critical_work, W(0.06), 1e-6);
  EXPECT_NEAR(state.damage, (W(0.2) - W(0.06)) / (400e6 - W(0.06)), 1e-12);
}

// ---------------------------------------------------------------- Cockcroft-Latham (4.1.22)

// sigma_1 of a general (rotated) stress with principal values 500, 100, -200 MPa: D = 500 MPa eps_p / W_c.
TEST(DamageCockcroftLatham, DamageIsLargestPrincipalStressWork) {
  DamageParams p;
  p.kind = DamageKind::CockcroftLatham;
  p.critical_work = 300e6;
  const DamageInput in = principal_stress(-200e6, 500e6, 100e6);
  ASSERT_GT(std::abs(in.stress_dev[3]) + std::abs(in.stress_dev[4]) + std::abs(in.stress_dev[5]), 1e7);
  EXPECT_NEAR(strained(steel(p), in, 0.3, 300).damage, 500e6 * 0.3 / 300e6, 1e-12);
  // Uniaxial tension: sigma_1 = sigma_eq.
  EXPECT_NEAR(strained(steel(p), tension(400e6, 1.0 / 3.0), 0.3, 300).damage, 0.4, 1e-12);
}

TEST(DamageCockcroftLatham, NoDamageWhileTheLargestPrincipalStressIsCompressive) {
  DamageParams p;
  p.kind = DamageKind::CockcroftLatham;
  p.critical_work = 300e6;
  EXPECT_EQ(strained(steel(p), principal_stress(-900e6, -100e6, -400e6), 0.3, 30).damage, 0.0);
}

// ---------------------------------------------------------------- Hosford-Coulomb (4.1.23-26)

DamageParams hosford_coulomb() {
  DamageParams p;
  p.kind = DamageKind::HosfordCoulomb;
  p.hc_a = 1.5, p.hc_b = 0.8, p.hc_c = 0.05, p.hc_n = 0.1;
  return p;
}

// Uniaxial tension (eta = 1/3, Lode parameter 1, f = (2/3, -1/3, -1/3)): the bracket is 1 + c and
// eps_f = b = 0.8, in any frame. Tolerances: near a double principal value the Lode angle from acos
// is good to ~1e-8 (sqrt of the round-off), and eps_f ~ bracket^(-1/n) multiplies that by 1/n = 10.
TEST(DamageHosfordCoulomb, UniaxialTensionFailsAtB) {
  const MaterialModel m = steel(hosford_coulomb());
  EXPECT_NEAR(strained(m, tension(1e9, 1.0 / 3.0), 0.4, 200).damage, 0.4 / 0.8, 1e-7);
  EXPECT_NEAR(strained(m, principal_stress(1e9, 0.0, 0.0), 0.4, 200).damage, 0.4 / 0.8, 1e-7);
}

// Shear (eta = 0, Lode parameter 0, f = (1/sqrt3, 0, -1/sqrt3)):
// eps_f = b (1 + c)^(1/n) [ (1 + 2^(a-1))^(1/a) / sqrt(3) ]^(-1/n) = 0.8 * 1.628895 * 0.681975 = 0.888692.
TEST(DamageHosfordCoulomb, ShearFailureStrainByHand) {
  const double hosford = std::pow(1.0 + std::sqrt(2.0), 1.0 / 1.5) / std::sqrt(3.0);
  const double eps_f = 0.8 * std::pow(1.05, 10.0) * std::pow(hosford, -10.0);
  EXPECT_NEAR(eps_f, 0.888692, 1e-6);
  const MaterialModel m = steel(hosford_coulomb());
  EXPECT_NEAR(strained(m, principal_stress(500e6, 0.0, -500e6), 0.4, 200).damage, 0.4 / eps_f, 1e-7);
}

// Uniaxial compression (eta = -1/3, Lode parameter -1, f = (1/3, 1/3, -2/3)): the bracket is 1 - c,
// eps_f = b ((1 + c) / (1 - c))^(1/n) = 0.8 (1.05 / 0.95)^10 = 2.176441.
TEST(DamageHosfordCoulomb, UniaxialCompressionFailureStrainByHand) {
  const double eps_f = 0.8 * std::pow(1.05 / 0.95, 10.0);
  EXPECT_NEAR(eps_f, 2.176441, 1e-6);
  const MaterialModel m = steel(hosford_coulomb());
  EXPECT_NEAR(strained(m, principal_stress(-1e9, 0.0, 0.0), 0.4, 200).damage, 0.4 / eps_f, 1e-7);
}

// Hosford-Coulomb's failure strain is regularised the same way: in uniaxial tension eps_f = b = 0.8,
// at h = h_ref / 4 with eps_loc = 0.2 it is 0.2 + 0.6 * 4 = 2.6.
TEST(DamageHosfordCoulomb, RegularisedByTheSize) {
  DamageParams p = hosford_coulomb();
  p.regularisation_length = 1e-3, p.localisation_strain = 0.2;
  DamageInput in = tension(1e9, 1.0 / 3.0);
  in.size = 0.25e-3;
  EXPECT_NEAR(strained(steel(p), in, 0.4, 200).damage, 0.4 / 2.6, 1e-7);
}

// ---------------------------------------------------------------- through update_material_point

// Pure shear at constant density (no spin, p = 0 with the linear EOS: eta = 0) of a perfectly
// plastic steel (yield 1 GPa): sigma_eq = 1 GPa throughout once yielded.
struct ShearPath {
  MaterialModel model;
  hvi::material::PointState state;
  static constexpr double dt = 1e-8;
  // Shear until eps_p reaches `target`: each step adds about 1e-4 of equivalent strain.
  void run_to(double target) {
    const double rate = 1e-4 * std::sqrt(3.0) / 2.0 / dt;  // d eps_eq = 2/sqrt(3) D_xy dt
    const std::array<double, 9> L = {0, rate, 0, rate, 0, 0, 0, 0, 0};
    while (state.plastic_strain < target && !state.failed)
      hvi::material::update_material_point(model, L.data(), dt, model.rho0, {}, state);
  }
};

ShearPath shear_path(const DamageParams& damage) {
  ShearPath path{steel(damage), {}};
  path.model.eos.params.kind = hvi::deck::EosKind::Linear;
  path.state.density = path.model.rho0;
  return path;
}

TEST(DamageThroughMaterialPoint, JohnsonCookInShear) {
  DamageParams p = ring_fit_jc();
  p.D4 = p.D5 = 0.0;  // eta = 0: eps_f = D1 + D2 = 0.85
  ShearPath path = shear_path(p);
  path.run_to(0.5);
  ASSERT_EQ(path.state.pressure, 0.0);
  EXPECT_NEAR(path.state.damage.damage, path.state.plastic_strain / 0.85, 1e-12);
  path.run_to(1.0);
  EXPECT_TRUE(path.state.failed);  // D = 1 at eps_p = 0.85
  EXPECT_NEAR(path.state.plastic_strain, 0.85, 1.1e-4);
  for (double s : path.state.stress_dev) EXPECT_EQ(s, 0.0);
}

// sigma_eq = 1 GPa, eta = 0: K = (1e18 * 2/3 * 1.3 / (2 E S))^t, (1 - D)^(2t+1) = 1 - (2t+1) K eps_p.
TEST(DamageThroughMaterialPoint, LemaitreInShear) {
  DamageParams p;
  p.kind = DamageKind::Lemaitre;
  p.critical_damage = 0.35, p.S = 60e6, p.t = 0.75;
  ShearPath path = shear_path(p);
  path.run_to(1.0);
  const double K = std::pow(1e18 * 2.0 / 3.0 * 1.3 / (2.0 * kE * 60e6), 0.75);
  EXPECT_NEAR(path.state.damage.damage, 1.0 - std::pow(1.0 - 2.5 * K * path.state.plastic_strain, 0.4), 1e-10);
  EXPECT_FALSE(path.state.failed);
}

// Rittel with its own softening (b = 1, no 2.3.27 coupling): the flow stress is (1 - D) 1 GPa, so
// beyond alpha dD/d eps_p = (1 - D) sigma_y / (W_frac - W_crit), W_crit = sigma_y alpha:
// D = 1 - exp(-sigma_y (eps_p - alpha) / (W_frac - W_crit)). The explicit coupling (C_D from the
// start of each step) follows it to first order in the increment: within 4 * 1e-4 / 2.
TEST(DamageThroughMaterialPoint, RittelSoftensItself) {
  DamageParams p;
  p.kind = DamageKind::Rittel;
  p.critical_strain = 0.05, p.fracture_energy = 300e6;
  ShearPath path = shear_path(p);
  path.run_to(0.3);
  const hvi::material::DamageState& d = path.state.damage;
  EXPECT_NEAR(d.critical_work, 1e9 * 0.05, 1e9 * 1e-12);
  EXPECT_NEAR(d.damage, (d.plastic_work - d.critical_work) / (300e6 - d.critical_work), 1e-9);
  const double exact = 1.0 - std::exp(-1e9 * (path.state.plastic_strain - 0.05) / 250e6);
  EXPECT_NEAR(d.damage, exact, 2e-4);
  EXPECT_GT(d.damage, 0.6);
  EXPECT_NEAR(hvi::material::von_mises(path.state.stress_dev), 1e9 * (1.0 - d.damage), 5e6);
}

}  // namespace
