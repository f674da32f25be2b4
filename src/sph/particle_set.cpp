#include "hvi/sph/particle_set.hpp"

namespace hvi::sph {

ParticleSet::ParticleSet() {
  auto state = [this](const char* name, FieldType type, int components) {
    return table.add_column(name, type, components, kPersistent);
  };
  auto scratch = [this](const char* name, int components) {
    return table.add_column(name, FieldType::F64, components, kScratch);
  };
  col.id = state("id", FieldType::U64, 1);
  col.body = state("body", FieldType::I32, 1);
  col.material = state("material", FieldType::I32, 1);
  col.failed = state("failed", FieldType::U8, 1);
  col.fix_mask = state("fix_mask", FieldType::U8, 1);
  col.position = state("position", FieldType::F64, 3);
  col.velocity = state("velocity", FieldType::F64, 3);  // at the half step t^{n-1/2}
  col.initial_position = state("initial_position", FieldType::F64, 3);
  col.fix_velocity = state("fix_velocity", FieldType::F64, 3);
  col.mass = state("mass", FieldType::F64, 1);
  col.spacing = state("spacing", FieldType::F64, 1);  // initial particle spacing (contact radius = spacing/2)
  col.contact_radius = state("contact_radius", FieldType::F64, 1);  // for walls (contact/walls.hpp)
  // The depth its penalty spring acted on at the last step, as a slave on an FE surface.
  col.contact_depth = state("contact_depth", FieldType::F64, 1);
  col.contact_stick = state("contact_stick", FieldType::F64, 3);  // friction on an FE surface
  col.density = state("density", FieldType::F64, 1);
  col.smoothing_length = state("smoothing_length", FieldType::F64, 1);
  col.initial_smoothing_length = state("initial_smoothing_length", FieldType::F64, 1);
  col.internal_energy = state("internal_energy", FieldType::F64, 1);  // specific, J/kg
  col.pressure = state("pressure", FieldType::F64, 1);
  col.stress_dev = state("stress_deviator", FieldType::F64, 6);
  col.plastic_strain = state("plastic_strain", FieldType::F64, 1);
  col.plastic_strain_rate = state("plastic_strain_rate", FieldType::F64, 1);
  col.temperature = state("temperature", FieldType::F64, 1);
  col.damage = state("damage", FieldType::F64, 1);
  col.plastic_work = state("plastic_work", FieldType::F64, 1);    // J/m^3 (Rittel damage)
  col.critical_work = state("critical_work", FieldType::F64, 1);  // Rittel's W_crit, < 0 until reached
  col.burn_fraction = state("burn_fraction", FieldType::F64, 1);  // explosives (4.1.28)
  col.lighting_time = state("lighting_time", FieldType::F64, 1);  // explosives: arrival of the detonation
  col.tie_segment = state("tie_segment", FieldType::I64, 1);
  col.tie_xi = state("tie_xi", FieldType::F64, 1);
  col.tie_eta = state("tie_eta", FieldType::F64, 1);
  col.tie_offset = state("tie_offset", FieldType::F64, 1);
  // Recomputed after a restart (the elements' partition depends on the rank count).
  col.tie_rank = state("tie_rank", FieldType::I32, 1);
  col.pair_contact_cap = state("pair_contact_cap", FieldType::F64, 1);

  col.sound_speed = scratch("sound_speed", 1);
  col.gradient_correction = scratch("gradient_correction", 6);  // B of the corrected kernel gradient
  col.pair_stress = scratch("pair_stress", 9);                  // what the force loop pairs (particle_rates.hpp)
  col.acceleration = scratch("acceleration", 3);
  col.deformation_gradient = scratch("deformation_gradient", 9);  // total-Lagrangian F (3.3.28)
  col.reference_density = scratch("reference_density", 1);        // total-Lagrangian rho0
  col.velocity_gradient = scratch("velocity_gradient", 9);  // L_ij = dv_i/dx_j, row-major
  col.heating_rate = scratch("heating_rate", 1);             // artificial-viscosity heating, W/kg
  col.signal_rate = scratch("signal_rate", 1);               // max_b mu_ab of 3.3.24, for the time step
  col.viscosity_switch = scratch("viscosity_switch", 1);     // the Balsara factor f (particle_rates.hpp)
  col.kick_velocity = scratch("kick_velocity", 6);           // the half kicks' mean velocities (pair_work.hpp)
  col.position_at_build = scratch("position_at_build", 3);
  col.smoothing_length_at_build = scratch("smoothing_length_at_build", 1);
}

}  // namespace hvi::sph
