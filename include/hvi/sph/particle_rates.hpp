#pragma once
// The SPH rate equations (thesis 3.3.2, 3.3.4) as two pair loops over a half neighbour list.
//
// CalcVelocityGradientForParticles gives the velocity gradient L_a (and through its trace the
// continuity equation drho_a/dt = -rho_a tr L_a):
//   plain (3.3.13):      L_a = (1/rho_a) sum_b m_b (v_b - v_a) (x) grad_a W_ab
//   corrected:           L_a = [sum_b V_b (v_b - v_a) (x) grad_a W_ab] B_a,
//                        B_a = [sum_b V_b grad_a W_ab (x) (x_b - x_a)]^-1   (V = m / rho)
// The correction (Randles & Libersky's normalisation, thesis 3.3.3 (i)) makes L exact for linear
// velocity fields, also at free surfaces where the plain sum misses the neighbours outside.
//
// CalcForcesForParticles gives the accelerations, each paired with its L so that the internal
// power sum_a m_a sigma_a : L_a / rho_a is exactly minus the power of the pair forces (energy is
// conserved by the semi-discrete scheme):
//   plain symmetric (3.3.13):  dv_a/dt = sum_b m_b (sigma_a/rho_a^2 + sigma_b/rho_b^2) grad_a W_ab
//   corrected symmetric:       dv_a/dt = sum_b m_b (sigma_a B_a + sigma_b B_b) grad_a W_ab / (rho_a rho_b)
//   fluid (3.3.9):             dv_a/dt = sum_b m_b (sigma_b - sigma_a) grad_a W_ab / (rho_a rho_b)
// each with the Monaghan-Gingold viscosity -m_b Pi_ab grad_a W_ab (3.3.23-25) and its heating.
// Kernels take spans over owned + ghost rows and never communicate (docs/design.md).
#include <cstdint>
#include <span>

#include "hvi/deck/model.hpp"
#include "hvi/sph/neighbour_list.hpp"

namespace hvi::sph {

// Which pair equations a run uses (from [sph] formulation and gradient_correction).
enum class PairForm { Plain, Corrected, Fluid };
PairForm pair_form(const deck::SphSettings& sph);

struct KinematicsInput {
  std::span<const double> position;  // [3 n_total]
  std::span<const double> velocity;  // [3 n_total]
  std::span<const double> mass;
  std::span<const double> smoothing_length;
  std::span<const double> density;   // [n_total] (ghost densities are used by the corrected form)
  std::size_t n_owned = 0;
  const NeighbourList* list = nullptr;
  // One kPair* per listed pair (pair_activity.hpp): which particles' stresses act through it, and so
  // whose velocity gradient sees the other (kPairCut: none, no viscosity either). Empty: every listed
  // pair is kPairFull.
  std::span<const std::uint8_t> pair_active;
  // [n_total] 1 for a particle whose material has strength. A solid's velocity gradient leaves out
  // its neighbours without strength (explosion products, fluids): they push it through the pair
  // forces, but they slide along it, so their velocity is no part of its deformation. Empty: every
  // neighbour counts.
  std::span<const std::uint8_t> solid;
};

struct KinematicsOutput {
  std::span<double> velocity_gradient;    // [9 n_owned], row-major dv_i/dx_j
  std::span<double> correction;           // [6 n_owned] symmetric B_a (identity for the plain forms)
  std::span<double> scratch;              // [15 n_total]
};

void calc_velocity_gradient_for_particles(deck::KernelKind kernel, PairForm form, const KinematicsInput& in,
                                          const KinematicsOutput& out);

// The per-particle stress tensor the force loop pairs up ([9 n_total], row-major):
// sigma/rho^2 (plain, fluid: sigma/rho^2 too) or sigma B (corrected), sigma = s - p I.
void calc_pair_stress(PairForm form, const double* stress_dev, double pressure, double density,
                      const double* correction, double* pair_stress);

struct ForceInput {
  KinematicsInput kinematics;
  std::span<const double> sound_speed;
  std::span<const double> pair_stress;     // [9 n_total]
  deck::ArtificialViscosity viscosity;
  // [n_total] the viscosity switch f of every row (balsara_switch); the pair's viscosity is scaled by
  // (f_a + f_b) / 2. Empty: no switch (f = 1).
  std::span<const double> viscosity_switch;
};

struct ForceOutput {
  std::span<double> acceleration;  // [3 n_total]; rows >= n_owned are scratch
  std::span<double> heating_rate;  // [n_total]; de/dt from the artificial viscosity
  std::span<double> signal_rate;   // [n_total]; max_b |mu_ab| of approaching pairs (3.3.24)
  // [listed pairs] Pi_ab of each pair as it acted (0 where it did not), and the factor f of its
  // kernel gradient grad_a W_ab = f (x_a - x_b) (0 where the pair did not act), for the pair work
  // (pair_work.hpp). Empty: not wanted.
  std::span<double> pair_viscosity = {};
  std::span<double> pair_gradient = {};
};

void calc_forces_for_particles(deck::KernelKind kernel, PairForm form, const ForceInput& in, const ForceOutput& out);

// Balsara's switch (J. Comput. Phys. 121 (1995) 357; as OpenRadioss's SPH), for the viscosity of
// a particle with velocity gradient L, sound speed c and smoothing length h:
//   f = |div v| / (|div v| + |curl v| + 1e-4 c / h),
// about 1 in compression (a shock, the foot of an impact) and small where the flow is a shear or a
// rotation, in which the Monaghan-Gingold term (it acts on every approaching pair) would otherwise
// add a viscous stress of order alpha rho c h |grad v| that the material does not have. The driver
// applies it to intact solids only (Simulation::update_viscosity_switch).
double balsara_switch(const double* L, double sound_speed, double smoothing_length);

// Kernel support in units of h.
double kernel_support(deck::KernelKind kernel);

}  // namespace hvi::sph
