#include <algorithm>

#include "element_kernels.hpp"
#include "hvi/fem/bulk_viscosity.hpp"

namespace hvi::fem {

ElementArrays ElementArrays::of(ElementSet& el) {
  const ElementColumns& c = el.col;
  ElementArrays a;
  a.points = el.points();
  a.mass = el.f64(c.mass).data();
  a.reference_volume = el.f64(c.reference_volume).data();
  a.volume = el.f64(c.volume).data();
  a.sound_speed = el.f64(c.sound_speed).data();
  a.hourglass_stress = el.f64(c.hourglass_stress).data();
  a.lighting_time = el.f64(c.lighting_time).data();
  a.bulk_viscosity = el.f64(c.bulk_viscosity).data();
  a.time_step = el.f64(c.time_step).data();
  a.density = el.f64(c.density).data();
  a.internal_energy = el.f64(c.internal_energy).data();
  a.pressure = el.f64(c.pressure).data();
  a.stress_dev = el.f64(c.stress_dev).data();
  a.plastic_strain = el.f64(c.plastic_strain).data();
  a.plastic_strain_rate = el.f64(c.plastic_strain_rate).data();
  a.temperature = el.f64(c.temperature).data();
  a.damage = el.f64(c.damage).data();
  a.plastic_work = el.f64(c.plastic_work).data();
  a.critical_work = el.f64(c.critical_work).data();
  a.burn_fraction = el.f64(c.burn_fraction).data();
  a.failed = el.u8(c.failed).data();
  return a;
}

material::PointState ElementArrays::load(std::size_t k) const {
  material::PointState s;
  s.density = density[k];
  s.internal_energy = internal_energy[k];
  s.pressure = pressure[k];
  std::copy(stress_dev + 6 * k, stress_dev + 6 * k + 6, s.stress_dev.begin());
  s.plastic_strain = plastic_strain[k];
  s.plastic_strain_rate = plastic_strain_rate[k];
  s.temperature = temperature[k];
  s.damage = {damage[k], plastic_work[k], critical_work[k]};
  s.burn_fraction = burn_fraction[k];
  s.failed = failed[k] != 0;
  return s;
}

void ElementArrays::store(std::size_t k, const material::PointState& s) const {
  density[k] = s.density;
  internal_energy[k] = s.internal_energy;
  pressure[k] = s.pressure;
  std::copy(s.stress_dev.begin(), s.stress_dev.end(), stress_dev + 6 * k);
  plastic_strain[k] = s.plastic_strain;
  plastic_strain_rate[k] = s.plastic_strain_rate;
  temperature[k] = s.temperature;
  damage[k] = s.damage.damage;
  plastic_work[k] = s.damage.plastic_work;
  critical_work[k] = s.damage.critical_work;
  burn_fraction[k] = s.burn_fraction;
  failed[k] = s.failed ? 1 : 0;
}

void keep_element_state(const ElementArrays& a, std::size_t e, const deck::FemSettings& fem, double volume,
                        double sound_speed, double bulk_viscosity, double length, double trace, ElementOutcome& out) {
  out.time_step = element_time_step(fem.bulk_linear, fem.bulk_quadratic, sound_speed, length, trace);
  a.volume[e] = volume;
  a.sound_speed[e] = sound_speed;
  a.bulk_viscosity[e] = bulk_viscosity;
  a.time_step[e] = out.time_step;
}

double advance_material_point(const ElementArrays& a, std::size_t k, std::size_t e, const ElementStep& step,
                              const double* L, double new_density, double q_mid, double length) {
  material::PointState s = a.load(k);
  s.internal_energy -= q_mid * (1.0 / new_density - 1.0 / s.density);
  material::PointContext context{step.time, a.lighting_time[e], length};
  // Only the regularised failure strain reads the size: no cube root per point for other models.
  if (step.model.damage.regularisation_length > 0.0) context.size = std::cbrt(a.reference_volume[e]);
  const double c = material::update_material_point(step.model, L, step.dt, new_density, context, s);
  a.store(k, s);
  return c;
}

}  // namespace hvi::fem
