#include "hvi/fem/element_set.hpp"

#include "hvi/fem/hex_hourglass.hpp"

namespace hvi::fem {

int points_per_element(ElementFormulation formulation) {
  return formulation == ElementFormulation::EightPoint ? 8 : 1;
}

ElementSet::ElementSet(ElementFormulation formulation) : formulation_(formulation) {
  auto state = [this](const char* name, FieldType type, int components) {
    return table.add_column(name, type, components, kPersistent);
  };
  const int P = points();
  col.id = state("id", FieldType::U64, 1);
  col.body = state("body", FieldType::I32, 1);
  col.material = state("material", FieldType::I32, 1);
  col.eroded = state("eroded", FieldType::U8, 1);  // ErosionBits (erosion.hpp); 0 while active
  col.connectivity = state("connectivity", FieldType::I64, 8);
  col.mass = state("mass", FieldType::F64, 1);                          // rho0 V0, never changes
  col.reference_volume = state("reference_volume", FieldType::F64, 1);  // V0
  col.volume = state("volume", FieldType::F64, 1);
  // The longitudinal sound speed at the end of the last step: the bulk viscosity of the next step
  // uses it before the material update gives the new one.
  col.sound_speed = state("sound_speed", FieldType::F64, 1);
  // q of the last step: the energy equation takes the mean of the old and new q, like the pressure.
  col.bulk_viscosity = state("bulk_viscosity", FieldType::F64, 1);
  // The last generalised hourglass forces Q (hex_hourglass.hpp): the state of the stiffness form, and
  // for both forms the start of the next step's trapezoidal hourglass work.
  col.hourglass_stress = state("hourglass_stress", FieldType::F64, kHourglassComponents);
  col.lighting_time = state("lighting_time", FieldType::F64, 1);  // explosives: arrival of the detonation

  col.density = state("density", FieldType::F64, P);
  col.internal_energy = state("internal_energy", FieldType::F64, P);  // specific, J/kg
  col.pressure = state("pressure", FieldType::F64, P);                 // EOS pressure, without q
  col.stress_dev = state("stress_deviator", FieldType::F64, 6 * P);
  col.plastic_strain = state("plastic_strain", FieldType::F64, P);
  col.plastic_strain_rate = state("plastic_strain_rate", FieldType::F64, P);
  col.temperature = state("temperature", FieldType::F64, P);
  col.damage = state("damage", FieldType::F64, P);
  col.plastic_work = state("plastic_work", FieldType::F64, P);    // J/m^3 (Rittel damage)
  col.critical_work = state("critical_work", FieldType::F64, P);  // Rittel's W_crit, < 0 until reached
  col.burn_fraction = state("burn_fraction", FieldType::F64, P);  // explosives (4.1.28)
  col.failed = state("failed", FieldType::U8, P);                 // the material point has failed

  col.time_step = table.add_column("time_step", FieldType::F64, 1, kScratch);            // dt_e of the last pass
}

}  // namespace hvi::fem
