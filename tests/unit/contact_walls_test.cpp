// Rigid walls (walls.hpp, thesis 4.2): the penalty force k delta along the normal with
// k = penalty * rho0 c^2 * spacing and delta = contact radius - distance, its energy 1/2 k delta^2,
// nothing without penetration, Coulomb friction against the tangential velocity capped by mu f_n and
// by what stops the particle in one step, several walls acting together, and the contact radius
// (s/2, or the initial distance to a wall when that is smaller), and the spring's time step set
// by particles about to touch.
#include <gtest/gtest.h>

#include <array>
#include <cmath>
#include <vector>

#include "hvi/contact/walls.hpp"

namespace {

using hvi::contact::calc_wall_forces_for_particles;
using hvi::contact::WallInput;
using hvi::deck::Wall;

// Particles for a wall test, one material per entry of wave_modulus.
struct Particles {
  std::vector<double> x, v, m, s, r;
  std::vector<std::int32_t> material;
  std::vector<double> wave_modulus = {7850.0 * 5000.0 * 5000.0, 2700.0 * 6000.0 * 6000.0};  // Pa
  double dt = 1e-7;
  // Contact radius s/2 unless given.
  void add(std::array<double, 3> position, std::array<double, 3> velocity, double mass, double spacing, int mat = 0,
           double radius = -1.0) {
    x.insert(x.end(), position.begin(), position.end());
    v.insert(v.end(), velocity.begin(), velocity.end());
    m.push_back(mass);
    s.push_back(spacing);
    r.push_back(radius < 0.0 ? 0.5 * spacing : radius);
    material.push_back(mat);
  }
  WallInput input() const { return {x, v, m, s, r, material, wave_modulus, m.size(), dt}; }
};

Wall floor_wall(double z, double penalty = 1.0, double friction = 0.0) {
  Wall w;
  w.point = {0.3, -0.2, z};  // any point of the plane
  w.normal = {0, 0, 1};
  w.penalty = penalty;
  w.friction = friction;
  return w;
}

// Spacing 2 mm, so the radius is 1 mm. The particle's centre is 0.6 mm above the floor at z = 0.1:
// delta = 1 - 0.6 = 0.4 mm. k = 2 * (7850 * 5000^2) * 0.002 = 7.85e8 N/m, f_n = k delta = 3.14e5 N,
// energy 1/2 k delta^2 = 62.8 J, frequency sqrt(k / m) with m = 0.0628 kg: sqrt(1.25e10) = 1.118e5 /s.
TEST(ContactWalls, PenaltyForceAlongTheNormal) {
  Particles p;
  p.add({0.01, 0.02, 0.1006}, {0, 0, -50}, 0.0628, 0.002);
  std::vector<double> force = {1.0, -2.0, 3.0};  // forces are added to what is there
  const auto r = calc_wall_forces_for_particles({floor_wall(0.1, 2.0)}, p.input(), force);
  const double k = 7.85e8, delta = 4e-4;
  EXPECT_NEAR(force[0], 1.0, 1e-12);
  EXPECT_NEAR(force[1], -2.0, 1e-12);
  EXPECT_NEAR(force[2], 3.0 + k * delta, 1e-6 * k * delta);
  EXPECT_NEAR(r.contact_energy, 0.5 * k * delta * delta, 1e-6 * 62.8);
  EXPECT_NEAR(r.contact_energy, 62.8, 1e-6);
  ASSERT_EQ(r.normal_force.size(), 1u);
  EXPECT_NEAR(r.normal_force[0], 3.14e5, 1e-3);
  EXPECT_NEAR(r.stiffest_frequency, std::sqrt(k / 0.0628), 1e-6 * r.stiffest_frequency);
  EXPECT_EQ(r.friction_power, 0.0);
}

TEST(ContactWalls, ObliqueWallAndMaterialStiffness) {
  Particles p;
  Wall w;
  w.point = {1.0, 0.0, 0.0};
  const double inv = 1.0 / std::sqrt(3.0);
  w.normal = {inv, inv, inv};
  w.penalty = 0.5;
  // 0.25 mm from the plane along the normal, spacing 1 mm (radius 0.5 mm): delta = 0.25 mm.
  const double d = 2.5e-4;
  p.add({1.0 + d * inv, d * inv, d * inv}, {0, 0, 0}, 0.0027, 0.001, 1);
  std::vector<double> force(3, 0.0);
  const auto r = calc_wall_forces_for_particles({w}, p.input(), force);
  const double k = 0.5 * (2700.0 * 6000.0 * 6000.0) * 0.001;  // 4.86e7 N/m, second material
  const double fn = k * 2.5e-4;
  for (int c = 0; c < 3; ++c) EXPECT_NEAR(force[c], fn * inv, 1e-6 * fn);
  EXPECT_NEAR(r.contact_energy, 0.5 * k * 2.5e-4 * 2.5e-4, 1e-9);
}

TEST(ContactWalls, NoForceWithoutPenetration) {
  // Dyadic numbers, so that "exactly touching" is exact: radius 2^-8 m above the plane z = 1/8.
  const double spacing = 0.0078125;
  Particles p;
  p.add({0.1, 0.2, 0.125 + 0.5 * spacing}, {5, 5, -5}, 0.0628, spacing);  // touching: delta = 0
  p.add({0.1, 0.2, 0.5}, {5, 5, -5}, 0.0628, spacing);                    // well clear
  std::vector<double> force(6, 0.0);
  const auto r = calc_wall_forces_for_particles({floor_wall(0.125, 1.0, 0.5)}, p.input(), force);
  for (int k = 0; k < 6; ++k) EXPECT_EQ(force[k], 0.0) << k;
  EXPECT_EQ(r.contact_energy, 0.0);
  EXPECT_EQ(r.normal_force[0], 0.0);
  EXPECT_EQ(r.friction_power, 0.0);
  EXPECT_EQ(r.stiffest_frequency, 0.0);
  // A hair closer, and the wall pushes.
  p.x[2] -= 1e-9;
  calc_wall_forces_for_particles({floor_wall(0.125, 1.0, 0.5)}, p.input(), force);
  EXPECT_GT(force[2], 0.0);
}

// A particle clear of the wall but close enough to reach it within the longest next step already
// sets the spring's time step (it would otherwise arrive at the free-flight step and penetrate
// deeper before the force starts); one that would not reach it, or moves away, does not.
TEST(ContactWalls, ParticleReachingTheWallWithinTheNextStepSetsTheSpringStep) {
  Particles p;
  // Radius 1 mm, centre 1.1 mm above the floor: 0.1 mm clear. At 200 m/s it covers 0.1 mm in 5e-7 s.
  p.add({0.0, 0.0, 0.1 + 1.1e-3}, {0, 0, -200}, 0.0628, 0.002);
  WallInput in = p.input();
  const double k = 7.85e8;  // as in PenaltyForceAlongTheNormal
  std::vector<double> force(3, 0.0);
  in.next_step = 6e-7;
  auto r = calc_wall_forces_for_particles({floor_wall(0.1, 2.0)}, in, force);
  EXPECT_EQ(force[2], 0.0);
  EXPECT_EQ(r.contact_energy, 0.0);
  EXPECT_NEAR(r.stiffest_frequency, std::sqrt(k / 0.0628), 1e-6 * r.stiffest_frequency);
  in.next_step = 4e-7;  // does not get there
  EXPECT_EQ(calc_wall_forces_for_particles({floor_wall(0.1, 2.0)}, in, force).stiffest_frequency, 0.0);
  p.v[2] = 200.0;  // moving away
  in = p.input();
  in.next_step = 6e-7;
  EXPECT_EQ(calc_wall_forces_for_particles({floor_wall(0.1, 2.0)}, in, force).stiffest_frequency, 0.0);
}

// Friction with mu = 0.3 on the floor; the particle slides with v_t = (3, 4, 0) m/s (|v_t| = 5) and
// approaches at 20 m/s (the normal velocity plays no part).
TEST(ContactWalls, FrictionOpposesSlidingCappedByCoulomb) {
  Particles p;
  p.dt = 1e-7;
  p.add({0, 0, 0.1006}, {3, 4, -20}, 0.0628, 0.002);
  std::vector<double> force(3, 0.0);
  const auto r = calc_wall_forces_for_particles({floor_wall(0.1, 1.0, 0.3)}, p.input(), force);
  const double fn = 7850.0 * 5000.0 * 5000.0 * 0.002 * 4e-4;  // 1.57e5 N
  const double ft = 0.3 * fn;  // m |v_t| / dt = 0.0628 * 5 / 1e-7 = 3.14e6 N is larger
  EXPECT_NEAR(force[0], -ft * 0.6, 1e-6 * ft);
  EXPECT_NEAR(force[1], -ft * 0.8, 1e-6 * ft);
  EXPECT_NEAR(force[2], fn, 1e-6 * fn);
  EXPECT_NEAR(r.friction_power, -ft * 5.0, 1e-6 * ft * 5.0);
  EXPECT_LT(r.friction_power, 0.0);
}

// A slow slide: mu f_n = 4.71e4 N would reverse the motion within the step; the force is capped at
// m |v_t| / dt = 0.0628 * 0.05 / 1e-6 = 3140 N, which stops it.
TEST(ContactWalls, FrictionNeverReversesTheSlide) {
  Particles p;
  p.dt = 1e-6;
  p.add({0, 0, 0.1006}, {0, -0.05, 0}, 0.0628, 0.002);
  std::vector<double> force(3, 0.0);
  const auto r = calc_wall_forces_for_particles({floor_wall(0.1, 1.0, 0.3)}, p.input(), force);
  const double cap = 0.0628 * 0.05 / 1e-6;
  EXPECT_NEAR(force[0], 0.0, 1e-9);
  EXPECT_NEAR(force[1], cap, 1e-9 * cap);
  EXPECT_NEAR(r.friction_power, -cap * 0.05, 1e-9 * cap);
  // The kick with this force leaves no tangential velocity: v + f dt / m = 0.
  EXPECT_NEAR(-0.05 + force[1] * p.dt / 0.0628, 0.0, 1e-12);
}

TEST(ContactWalls, NoFrictionWithoutSlidingOrCoefficient) {
  Particles p;
  p.add({0, 0, 0.1006}, {0, 0, -3}, 0.0628, 0.002);  // pure normal approach
  std::vector<double> force(3, 0.0);
  auto r = calc_wall_forces_for_particles({floor_wall(0.1, 1.0, 0.3)}, p.input(), force);
  EXPECT_EQ(force[0], 0.0);
  EXPECT_EQ(force[1], 0.0);
  EXPECT_EQ(r.friction_power, 0.0);
  Particles q;
  q.add({0, 0, 0.1006}, {7, 0, 0}, 0.0628, 0.002);
  std::vector<double> f2(3, 0.0);
  r = calc_wall_forces_for_particles({floor_wall(0.1, 1.0, 0.0)}, q.input(), f2);
  EXPECT_EQ(f2[0], 0.0);
  EXPECT_EQ(r.friction_power, 0.0);
}

// A particle in the corner between the floor z = 0 and a side wall x = 0 (normal +x), and a second
// particle touching only the floor with a stiffer penalty.
TEST(ContactWalls, SeveralWallsAddUp) {
  Particles p;
  p.add({0.0007, 0.5, 0.0008}, {0, 0, 0}, 0.0628, 0.002);  // delta_x = 0.3 mm, delta_z = 0.2 mm
  p.add({0.5, 0.5, 0.0005}, {0, 0, 0}, 0.01, 0.002);       // delta_z = 0.5 mm
  Wall side;
  side.point = {0, 0, 0};
  side.normal = {1, 0, 0};
  side.penalty = 3.0;
  const Wall floor = floor_wall(0.0, 1.0);
  std::vector<double> force(6, 0.0);
  const auto r = calc_wall_forces_for_particles({floor, side}, p.input(), force);
  const double k_floor = 7850.0 * 5000.0 * 5000.0 * 0.002;  // 3.925e8
  const double k_side = 3.0 * k_floor;
  EXPECT_NEAR(force[0], k_side * 3e-4, 1e-6 * k_side * 3e-4);
  EXPECT_NEAR(force[2], k_floor * 2e-4, 1e-6 * k_floor * 2e-4);
  EXPECT_NEAR(force[5], k_floor * 5e-4, 1e-6 * k_floor * 5e-4);
  EXPECT_EQ(force[1], 0.0);
  EXPECT_EQ(force[3], 0.0);
  ASSERT_EQ(r.normal_force.size(), 2u);
  EXPECT_NEAR(r.normal_force[0], k_floor * (2e-4 + 5e-4), 1e-6 * k_floor * 7e-4);
  EXPECT_NEAR(r.normal_force[1], k_side * 3e-4, 1e-6 * k_side * 3e-4);
  const double energy = 0.5 * k_floor * (2e-4 * 2e-4 + 5e-4 * 5e-4) + 0.5 * k_side * 3e-4 * 3e-4;
  EXPECT_NEAR(r.contact_energy, energy, 1e-9 * energy);
  // Stiffest: max(sqrt(3 k / 0.0628), sqrt(k / 0.01)) = sqrt(k / 0.01) (1/0.01 > 3/0.0628).
  EXPECT_NEAR(r.stiffest_frequency, std::sqrt(k_floor / 0.01), 1e-9 * r.stiffest_frequency);
}

// A particle whose contact radius was reduced (it started 0.3 mm from the wall, spacing 2 mm) is in
// contact only once it is closer than 0.3 mm: at 0.25 mm, delta = 0.05 mm; the spacing still sets k.
TEST(ContactWalls, PenetrationIsMeasuredFromTheContactRadius) {
  Particles p;
  p.add({0, 0, 0.1 + 3e-4}, {0, 0, 0}, 0.0628, 0.002, 0, 3e-4);   // touching: no force
  p.add({0, 0, 0.1 + 2.5e-4}, {0, 0, 0}, 0.0628, 0.002, 0, 3e-4);
  std::vector<double> force(6, 0.0);
  const auto r = calc_wall_forces_for_particles({floor_wall(0.1)}, p.input(), force);
  const double k = 7850.0 * 5000.0 * 5000.0 * 0.002;
  EXPECT_NEAR(force[2], 0.0, 1e-6 * k * 5e-5);
  EXPECT_NEAR(force[5], k * 5e-5, 1e-6 * k * 5e-5);
  EXPECT_NEAR(r.contact_energy, 0.5 * k * 5e-5 * 5e-5, 1e-5 * 0.5 * k * 5e-5 * 5e-5);
}

TEST(ContactWalls, ContactRadiusIsHalfSpacingOrTheInitialGap) {
  const std::vector<Wall> walls = {floor_wall(0.0), [] {
                                     Wall side;
                                     side.point = {1.0, 0.0, 0.0};
                                     side.normal = {-1.0, 0.0, 0.0};  // allowed side x < 1
                                     return side;
                                   }()};
  const double s = 0.002;
  const double far[3] = {0.5, 0.0, 0.5};
  EXPECT_EQ(hvi::contact::contact_radius(walls, far, s), 0.5 * s);
  const double near_floor[3] = {0.5, 0.0, 4e-4};  // 0.4 mm above the floor
  EXPECT_NEAR(hvi::contact::contact_radius(walls, near_floor, s), 4e-4, 1e-15);
  const double corner[3] = {1.0 - 3e-4, 0.0, 6e-4};  // 0.3 mm from the side wall, 0.6 mm from the floor
  EXPECT_NEAR(hvi::contact::contact_radius(walls, corner, s), 3e-4, 1e-15);
  const double behind[3] = {0.5, 0.0, -4e-4};  // behind the floor: keeps s/2 (and is pushed out)
  EXPECT_EQ(hvi::contact::contact_radius(walls, behind, s), 0.5 * s);
  EXPECT_EQ(hvi::contact::contact_radius({}, near_floor, s), 0.5 * s);
}

}  // namespace
