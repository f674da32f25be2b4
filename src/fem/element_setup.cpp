#include "hvi/fem/element_setup.hpp"

#include <cmath>

#include "hvi/fem/erosion.hpp"
#include "hvi/fem/hex_geometry.hpp"
#include "hvi/material/damage.hpp"
#include "hvi/material/eos.hpp"
#include "hvi/material/material_point.hpp"

namespace hvi::fem {

HexVectors element_corners(const ElementSet& elements, std::span<const double> node_position, std::size_t e) {
  const auto conn = elements.connectivity();
  HexVectors c;
  for (int I = 0; I < 8; ++I) {
    const std::size_t n = 3 * static_cast<std::size_t>(conn[8 * e + I]);
    c.x[I] = node_position[n];
    c.y[I] = node_position[n + 1];
    c.z[I] = node_position[n + 2];
  }
  return c;
}

std::size_t initialize_elements(ElementSet& elements, std::span<const double> node_position,
                                std::span<const material::MaterialModel> materials) {
  const ElementColumns& col = elements.col;
  const auto id = elements.id();
  const auto material = elements.i32(col.material);
  auto eroded = elements.u8(col.eroded);
  auto mass = elements.f64(col.mass), V0 = elements.f64(col.reference_volume), V = elements.f64(col.volume);
  auto c = elements.f64(col.sound_speed), lighting = elements.f64(col.lighting_time);
  auto rho = elements.f64(col.density), e = elements.f64(col.internal_energy), p = elements.f64(col.pressure);
  auto T = elements.f64(col.temperature), damage = elements.f64(col.damage);
  auto critical_work = elements.f64(col.critical_work);
  const int P = elements.points();
  std::size_t inverted = 0;
  for (std::size_t i = 0; i < elements.n_owned; ++i) {
    const HexVectors x = element_corners(elements, node_position, i);
    HexVectors B;
    calc_volume_gradient(x, B);
    const material::MaterialModel& m = materials[material[i]];
    V0[i] = V[i] = hex_volume(x, B);
    mass[i] = m.rho0 * V0[i];
    lighting[i] = HUGE_VAL;
    // An explosive starts with its detonation energy E0 (per unit initial volume, 4.1.27), unburnt.
    const double e0 = m.eos.params.kind == deck::EosKind::Jwl ? m.eos.params.E0 / m.rho0 : 0.0;
    double centroid[3] = {0.0, 0.0, 0.0};  // where the element's grain of initial damage is looked up
    for (int a = 0; a < 8; ++a) {
      centroid[0] += 0.125 * x.x[a];
      centroid[1] += 0.125 * x.y[a];
      centroid[2] += 0.125 * x.z[a];
    }
    for (int g = 0; g < P; ++g) {
      const std::size_t k = static_cast<std::size_t>(P) * i + g;
      rho[k] = m.rho0;
      e[k] = e0;
      p[k] = m.is_explosive() ? 0.0 : material::eos_pressure(m.eos, m.rho0, e0);
      T[k] = m.thermal.room_temperature;
      damage[k] = material::initial_damage(m.damage, id[i], centroid);
      critical_work[k] = -1.0;
    }
    c[i] = material::longitudinal_sound_speed(m, m.rho0, e0);
    if (!(V0[i] > 0.0)) {
      eroded[i] = kErodedInverted;
      ++inverted;
    }
  }
  return inverted;
}

void calc_lumped_mass_for_nodes(const ElementSet& elements, std::span<double> node_mass,
                                std::span<const std::int32_t> corner_slot, std::span<double> interface_mass) {
  const auto conn = elements.connectivity();
  const auto mass = elements.f64(elements.col.mass);
  const auto eroded = elements.u8(elements.col.eroded);
  // The eighth is exact, so a fused multiply-add rounds as the product and the sum do: the sum
  // has the same bits here and in the plan.
  for (std::size_t i = 0; i < elements.n_owned; ++i)
    for (int I = 0; I < 8; ++I) {
      const double m = eroded[i] ? 0.0 : 0.125 * mass[i];
      if (const std::int32_t s = corner_slot.empty() ? -1 : corner_slot[8 * i + I]; s >= 0)
        interface_mass[s] = m;
      else
        node_mass[static_cast<std::size_t>(conn[8 * i + I])] += m;
    }
}

}  // namespace hvi::fem
