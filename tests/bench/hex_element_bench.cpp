// Hex element throughput: the element force pass (kinematics on x^{n-1/2} and x^n, the shared
// material update, bulk viscosity, hourglass control, force scatter, time step) on a structured
// cube of n^3 elements, one core. A minimal leapfrog around it moves the nodes so the pass sees a
// live deformation; only calc_forces_for_elements is timed. Cases:
//   sedov      ideal gas (gamma 1.4, strength none), energy in the corner element, symmetry planes
//   steel      elastic-plastic steel (linear hardening) at 300 m/s against a fixed plane, viscous
//              hourglass control (then the stiffness form, the B-bar element, and the assumed-strain
//              element with a stiffness spring of 0.02)
// Usage: build/tests/bench/hex_element_bench [steps] [n] [case]   (defaults 100, 30, all cases)
// Prints element-cycles per second per core (LULESH's zone-cycles/s measure) for each case.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <vector>

#include "../unit/fem_test_support.hpp"
#include "hvi/fem/element_forces.hpp"
#include "hvi/fem/element_setup.hpp"

namespace {

struct Case {
  const char* name;
  hvi::material::MaterialModel material;
  hvi::fem::ElementFormulation formulation;
  hvi::deck::HourglassKind hourglass;
  double speed;  // initial velocity -z (m/s); 0 for the Sedov case
  hvi::deck::ElementKind element = hvi::deck::ElementKind::OnePoint;  // of an EightPoint set: B-bar
};

// Runs `steps` leapfrog steps; returns the seconds spent in the element pass, the mean dt and the
// share of material points that have yielded.
double run(const Case& c, int steps, int n, double* mean_dt, double* plastic_share) {
  const double h = 1e-3;
  hvi::test::BoxMesh mesh = hvi::test::box_mesh(n, h);
  const std::vector<hvi::material::MaterialModel> materials = {c.material};
  hvi::fem::ElementSet el = hvi::test::element_set(mesh.connectivity, mesh.position, materials, c.formulation);
  const bool sedov = c.speed == 0.0;
  for (int g = 0; sedov && g < el.points(); ++g) el.f64(el.col.internal_energy)[g] = 1e7;  // J/kg, corner element

  const std::size_t nodes = mesh.nodes();
  std::vector<double> mass(nodes, 0.0), v(3 * nodes, 0.0), f(3 * nodes, 0.0);
  hvi::fem::calc_lumped_mass_for_nodes(el, mass);
  for (std::size_t k = 0; k < nodes; ++k) v[3 * k + 2] = -c.speed;
  // Held velocity components: symmetry planes x, y, z = 0 (Sedov), the plane z = 0 (steel).
  auto held = [&](std::size_t node, int d) {
    const double x = mesh.position[3 * node + d];
    return sedov ? x == 0.0 : (d == 2 && mesh.position[3 * node + 2] == 0.0);
  };
  for (std::size_t k = 0; k < nodes; ++k)
    for (int d = 0; d < 3; ++d)
      if (held(k, d)) v[3 * k + d] = 0.0;

  hvi::fem::ElementForceInput in;
  in.node_position = mesh.position;
  in.node_velocity = v;
  in.materials = materials;
  in.settings.element = c.element;
  in.settings.hourglass = c.hourglass;
  in.settings.hourglass_coefficient = c.hourglass == hvi::deck::HourglassKind::Viscous ? 0.1 : 0.05;
  if (c.element == hvi::deck::ElementKind::AssumedStrain) in.settings.hourglass_coefficient = 0.02;
  in.first = 0;
  in.last = el.n_owned;
  double seconds = 0.0, dt_sum = 0.0, dt = 0.0;
  for (int s = 0; s <= steps; ++s) {
    std::fill(f.begin(), f.end(), 0.0);
    in.dt = dt;
    const auto start = std::chrono::steady_clock::now();
    const hvi::fem::ElementForceResult r = hvi::fem::calc_forces_for_elements(in, el, f);
    if (s > 0) seconds += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    dt = 0.5 * r.min_time_step;  // a conservative CFL factor for the bench
    dt_sum += s > 0 ? dt : 0.0;
    for (std::size_t k = 0; k < nodes; ++k)
      for (int d = 0; d < 3; ++d) {
        const std::size_t i = 3 * k + d;
        v[i] = held(k, d) ? 0.0 : v[i] + dt * f[i] / mass[k];
        mesh.position[i] += dt * v[i];
      }
    in.time += dt;
  }
  *mean_dt = dt_sum / steps;
  std::size_t eroded = 0, plastic = 0;
  for (auto flag : el.u8(el.col.eroded)) eroded += flag != 0;
  for (double eps : el.f64(el.col.plastic_strain)) plastic += eps > 0.0;
  *plastic_share = static_cast<double>(plastic) / static_cast<double>(el.f64(el.col.plastic_strain).size());
  if (eroded) std::printf("  (%zu elements eroded)\n", eroded);
  return seconds;
}

}  // namespace

int main(int argc, char** argv) {
  const int steps = argc > 1 ? std::atoi(argv[1]) : 100;
  const int n = argc > 2 ? std::atoi(argv[2]) : 30;
  const int only = argc > 3 ? std::atoi(argv[3]) : -1;  // 0-4: one case
  using hvi::deck::HourglassKind;
  using hvi::fem::ElementFormulation;
  const Case cases[] = {
      {"sedov ideal gas, one point, viscous hourglass", hvi::test::ideal_gas(), ElementFormulation::OnePoint,
       HourglassKind::Viscous, 0.0},
      {"plastic steel, one point, viscous hourglass", hvi::test::plastic_steel(), ElementFormulation::OnePoint,
       HourglassKind::Viscous, 300.0},
      {"plastic steel, one point, stiffness hourglass", hvi::test::plastic_steel(), ElementFormulation::OnePoint,
       HourglassKind::Stiffness, 300.0},
      {"plastic steel, B-bar", hvi::test::plastic_steel(), ElementFormulation::EightPoint, HourglassKind::Viscous, 300.0},
      {"plastic steel, assumed strain, stiffness 0.02", hvi::test::plastic_steel(), ElementFormulation::EightPoint,
       HourglassKind::Stiffness, 300.0, hvi::deck::ElementKind::AssumedStrain},
  };
  std::printf("hex_element_bench: %d^3 = %d elements, %d steps, 1 core\n", n, n * n * n, steps);
  for (int i = 0; i < 5; ++i) {
    if (only >= 0 && i != only) continue;
    const Case& c = cases[i];
    double mean_dt = 0.0, plastic = 0.0;
    const double seconds = run(c, steps, n, &mean_dt, &plastic);
    const double rate = static_cast<double>(n) * n * n * steps / seconds;
    std::printf("%-48s element-cycles/s per core: %.4g  (%.3f s in the pass, mean dt %.3g s, %.0f %% plastic)\n",
                c.name, rate, seconds, mean_dt, 100.0 * plastic);
  }
  return 0;
}
