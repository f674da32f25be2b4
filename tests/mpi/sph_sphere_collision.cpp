// Two elastic SPH spheres collide head-on and separate (the hybrid issue; thesis 4.2.9-4.2.10): with
// the particle penalty contact that two SPH solids get by default, the restitution is above 0.9 and
// the contact lasts as long as Hertz's theory says, within 15 %:
//   t_c = 2.868 (m*^2 / (R* E*^2 v))^(1/5),  m* = m/2, R* = R/2, E* = E / (2 (1 - nu^2)),
// v the closing speed (Johnson, Contact Mechanics, 1985, 11.2; 27.5 us here; measured 27.2 us,
// peak 115.9 kN against 109.9 kN, restitution 0.945). The spheres (R = 10 mm,
// 1 mm spacing, steel_elastic) use the cylindrical distribution with the collision across its axis,
// so the contact zone is a curved surface of particles (a cut lattice has a flat facet about
// sqrt(R s) wide at its pole, a flat punch twice as stiff as Hertz's sphere). Also: the contact
// force's peak within 15 % of Hertz's F_max = 4/3 E* sqrt(R*) d^(3/2), the energy error below 1e-3,
// momentum conserved to 1e-12 of m v. Two blocks placed face to face, closer than the contact
// distance, start in contact without force (they stay at rest). The same with total-Lagrangian bodies (their contact pairs come
// from a list of the current positions, their bonds from the reference one). With kind = "none" the
// spheres pass through each other untouched (the pairs leave the SPH sums and no contact replaces
// them).
// ranks: 1 2
// sanitized: no (196 s under the sanitizers against 62 s; the SPH particle contact, also of
// total-Lagrangian bodies, runs sanitized in sph_rank_equivalence)
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

#include "hvi/driver/simulation.hpp"
#include "test_support.hpp"

namespace {

constexpr double kRadius = 10e-3, kSpeed = 25.0;

std::string deck(const std::string& contact, const std::string& end_time = "60e-6") {
  return R"(
[run]
end_time = )" + end_time + R"(
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "left"
material = "steel"
spacing = 1e-3
shape = { kind = "sphere", radius = 10e-3, center = [-10.55e-3, 0, 0] }
distribution = "cylindrical"
velocity = [25, 0, 0]
[[body]]
name = "right"
material = "steel"
spacing = 1e-3
shape = { kind = "sphere", radius = 10e-3, center = [10.55e-3, 0, 0] }
distribution = "cylindrical"
velocity = [-25, 0, 0]
)" + contact;
}

struct Collision {
  double first_contact = -1.0, last_contact = -1.0, peak_force = 0.0;
  double restitution = 0.0, worst_energy = 0.0, worst_momentum = 0.0;
};

Collision collide(const std::string& name, const std::string& contact, const std::string& end_time = "60e-6") {
  const std::string dir = hvi::test::scratch_dir(name + "_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "spheres.toml", deck(contact, end_time));
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  Collision out;
  double m_v = 0.0;
  while (true) {
    sim.compute_forces();
    const bool last = sim.clock().time >= model.run.end_time * (1 - 1e-12);
    sim.kick(last);
    const hvi::driver::Totals& t = sim.totals();
    if (sim.clock().step == 0) m_v = 0.5 * t.mass * kSpeed;
    const double force = t.pair_force.empty() ? 0.0 : std::abs(t.pair_force[0][0]);
    if (force > 0.0) {
      if (out.first_contact < 0.0) out.first_contact = sim.clock().time;
      out.last_contact = sim.clock().time;
    }
    out.peak_force = std::max(out.peak_force, force);
    out.worst_energy = std::max(out.worst_energy, std::abs(t.energy_error));
    out.worst_momentum = std::max(out.worst_momentum, std::hypot(t.momentum[0], t.momentum[1], t.momentum[2]) / m_v);
    if (last) break;
    sim.drift();
  }
  const std::vector<hvi::driver::BodyTotals> bodies = sim.body_totals();
  out.restitution = (bodies[1].velocity[0] - bodies[0].velocity[0]) / (2.0 * kSpeed);
  return out;
}

// Hertz's contact time and peak force for the deck's spheres.
struct Hertz {
  double time, force;
};
Hertz hertz() {
  const double E = 210e9, nu = 0.3, rho = 7850;
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * kRadius * kRadius * kRadius;
  const double m_star = m / 2, r_star = kRadius / 2, e_star = E / (2 * (1 - nu * nu)), v = 2 * kSpeed;
  const double depth = std::pow(15 * m_star * v * v / (16 * e_star * std::sqrt(r_star)), 0.4);
  return {2.868 * std::pow(m_star * m_star / (r_star * e_star * e_star * v), 0.2),
          4.0 / 3.0 * e_star * std::sqrt(r_star) * std::pow(depth, 1.5)};
}

void expect_hertz(const std::string& name, const std::string& settings) {
  const Collision c = collide(name, settings);
  const Hertz h = hertz();
  const double duration = c.last_contact - c.first_contact;
  if (hvi::test::comm_rank() == 0)
    std::printf("%s: contact %.2f us (Hertz %.2f us), peak %.1f kN (Hertz %.1f kN), restitution %.3f, "
                "energy error %.2e, momentum %.1e of m v\n",
                name.c_str(), duration * 1e6, h.time * 1e6, c.peak_force * 1e-3, h.force * 1e-3, c.restitution, c.worst_energy,
                c.worst_momentum);
  ASSERT_GT(c.first_contact, 0.0) << "the spheres never touched";
  EXPECT_LT(c.last_contact, 59e-6) << "the spheres must have separated before the end";
  EXPECT_NEAR(duration / h.time, 1.0, 0.15);
  EXPECT_NEAR(c.peak_force / h.force, 1.0, 0.15);
  EXPECT_GT(c.restitution, 0.9);
  EXPECT_LT(c.worst_energy, 1e-3);
  EXPECT_LT(c.worst_momentum, 1e-12);
}

TEST(SphSphereCollision, PenaltyContactSeparatesAfterHertzContactTime) { expect_hertz("sphere_collision", ""); }

TEST(SphSphereCollision, TotalLagrangianSpheresToo) {
  expect_hertz("sphere_collision_tl", "[sph]\nformulation = \"total_lagrangian\"\n");
}

TEST(SphSphereCollision, BodiesPlacedInContactStartWithoutForce) {
  const std::string dir = hvi::test::scratch_dir("blocks_in_contact_np" + std::to_string(hvi::test::comm_size()));
  const hvi::deck::Model model = hvi::test::parse_deck_text(dir, "blocks.toml", R"(
[run]
end_time = 1.0
[[material]]
name = "steel"
include = "materials/steel_elastic.toml"
[[body]]
name = "lower"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, -5e-3], max = [5e-3, 5e-3, 0] }
[[body]]
name = "upper"
material = "steel"
spacing = 1e-3
shape = { kind = "box", min = [0, 0, -0.3e-3], max = [5e-3, 5e-3, 4.7e-3] }
)");
  hvi::driver::Simulation sim(model, MPI_COMM_WORLD);
  double worst = 0.0;
  for (int step = 0; step < 50; ++step) {
    sim.compute_forces();
    sim.kick(false);
    worst = std::max(worst, sim.totals().kinetic);
    sim.drift();
  }
  if (hvi::test::comm_rank() == 0) std::printf("blocks placed in contact: kinetic energy at most %.2e J\n", worst);
  EXPECT_LT(worst, 1e-20) << "bodies 0.7 spacings apart (contact distance 1.5) must not be pushed apart";
}

TEST(SphSphereCollision, NoneLetsThemPassThrough) {
  // By 35 us the spheres overlap by 0.65 mm (they touch at 22 us): a contact would have pushed.
  const Collision c =
      collide("sphere_collision_none", "[[contact]]\nbodies = [\"left\", \"right\"]\nkind = \"none\"\n", "35e-6");
  if (hvi::test::comm_rank() == 0) std::printf("none: restitution %.15f\n", c.restitution);
  EXPECT_EQ(c.first_contact, -1.0);
  EXPECT_NEAR(c.restitution, -1.0, 1e-12) << "each sphere keeps its velocity";
}

}  // namespace
