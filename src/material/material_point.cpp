#include "hvi/material/material_point.hpp"

#include <algorithm>
#include <cmath>

#include "hvi/material/explosive_burn.hpp"

namespace hvi::material {

namespace {

// Jaumann rotation terms (W s - s W) for symmetric s, written out per component (Voigt order).
Voigt6 jaumann_rotation(const double* L, const Voigt6& s) {
  const double w_yz = 0.5 * (L[5] - L[7]);  // W_23 = -W_32
  const double w_xz = 0.5 * (L[2] - L[6]);  // W_13
  const double w_xy = 0.5 * (L[1] - L[3]);  // W_12
  const double sxx = s[0], syy = s[1], szz = s[2], syz = s[3], sxz = s[4], sxy = s[5];
  return {2.0 * (w_xy * sxy + w_xz * sxz),
          2.0 * (-w_xy * sxy + w_yz * syz),
          2.0 * (-w_xz * sxz - w_yz * syz),
          w_yz * (szz - syy) - w_xy * sxz - w_xz * sxy,
          w_xz * (szz - sxx) + w_xy * syz - w_yz * sxy,
          w_xy * (syy - sxx) + w_xz * syz + w_yz * sxz};
}

}  // namespace

double longitudinal_sound_speed(const MaterialModel& model, double rho, double e) {
  const double c2 = eos_bulk_sound_speed_squared(model.eos, rho, e) + 4.0 * model.shear_modulus / (3.0 * rho);
  return std::sqrt(c2);
}

double update_material_point(const MaterialModel& model, const double* L, double dt, double new_density,
                             const PointContext& context, PointState& state) {
  const double old_density = state.density;
  const double D[6] = {L[0], L[4], L[8], 0.5 * (L[5] + L[7]), 0.5 * (L[2] + L[6]), 0.5 * (L[1] + L[3])};
  const double trace = D[0] + D[1] + D[2];
  const double coupling = damage_coupling(model.damage, state.damage.damage);
  const double shear_modulus = model.shear_modulus * coupling * modulus_factor(model, state.temperature);

  const Voigt6 s_old = state.stress_dev;
  Voigt6& s = state.stress_dev;
  ReturnResult plastic;
  if (model.has_strength() && !state.failed) {
    const Voigt6 rotation = jaumann_rotation(L, s_old);
    for (int k = 0; k < 6; ++k) {
      const double dev_rate = (k < 3) ? D[k] - trace / 3.0 : D[k];
      s[k] = s_old[k] + dt * (2.0 * shear_modulus * dev_rate + rotation[k]);
    }
    plastic = radial_return(model, s, state.plastic_strain, state.temperature, dt, shear_modulus, coupling);
  } else {
    s = Voigt6{};
  }
  state.plastic_strain_rate = dt > 0.0 ? plastic.plastic_increment / dt : 0.0;

  // Explosives burn: the pressure is F p_EOS (4.1.28).
  double burn = 1.0;
  if (model.is_explosive()) {
    state.burn_fraction = burn_fraction(model.explosive, model.eos, context.time, context.lighting_time,
                                        context.spacing, new_density, state.burn_fraction);
    burn = state.burn_fraction;
  }

  // Energy with trapezoidal stress work and closed-form end pressure.
  const double rho_mid = 0.5 * (old_density + new_density);
  Voigt6 s_mid;
  for (int k = 0; k < 6; ++k) s_mid[k] = 0.5 * (s_old[k] + s[k]);
  const Voigt6 D_voigt{D[0], D[1], D[2], D[3], D[4], D[5]};
  const double deviatoric_work = dt * double_dot(s_mid, D_voigt) / rho_mid;
  const double dv = 1.0 / new_density - 1.0 / old_density;
  const EosCoefficients c = eos_coefficients(model.eos, new_density);
  const double A = burn * c.A, B = burn * c.B;
  double e_new = context.energy_from_pairs
                     ? state.internal_energy
                     : (state.internal_energy + deviatoric_work - 0.5 * (state.pressure + A) * dv) / (1.0 + 0.5 * B * dv);
  double p_new = A + B * e_new;
  if (state.failed && p_new < 0.0 && !context.energy_from_pairs) {
    // A failed point carries no tension: the pressure that does work at the end of the step is 0,
    // not the EOS's tension, which would otherwise heat an expanding failed point out of nothing.
    e_new = state.internal_energy + deviatoric_work - 0.5 * state.pressure * dv;
    p_new = 0.0;
  }
  state.internal_energy = e_new;
  state.pressure = p_new;
  state.density = new_density;

  if (plastic.plastic_increment > 0.0) {
    if (model.thermal.specific_heat > 0.0) {
      const double plastic_work = plastic.mean_flow_stress * plastic.plastic_increment / rho_mid;  // J/kg
      state.temperature += model.thermal.taylor_quinney * plastic_work / model.thermal.specific_heat;
    }
    if (model.has_damage()) {
      DamageInput in;
      in.stress_dev = s;
      in.pressure = state.pressure;
      in.plastic_strain = state.plastic_strain;
      in.plastic_increment = plastic.plastic_increment;
      in.plastic_strain_rate = state.plastic_strain_rate;
      in.temperature = state.temperature;
      in.flow_stress = plastic.mean_flow_stress;
      in.size = context.size;
      accumulate_damage(model, in, state.damage);
    }
  }
  if (model.has_damage() && !state.failed && damage_failed(model.damage, state.damage, state.pressure))
    state.failed = true;
  if (state.failed) {
    // Failed material carries no shear and no tension (thesis 3.3.5).
    s = Voigt6{};
    state.pressure = std::max(state.pressure, 0.0);
  }
  return std::sqrt(eos_bulk_sound_speed_squared(model.eos, new_density, e_new) +
                   4.0 * shear_modulus / (3.0 * new_density));
}

}  // namespace hvi::material
