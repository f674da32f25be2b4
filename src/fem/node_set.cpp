#include "hvi/fem/node_set.hpp"

namespace hvi::fem {

NodeSet::NodeSet() {
  auto state = [this](const char* name, FieldType type, int components) {
    return table.add_column(name, type, components, kPersistent);
  };
  col.id = state("id", FieldType::U64, 1);
  col.body = state("body", FieldType::I32, 1);
  // The material of the node's body: walls take their penalty stiffness from it.
  col.material = state("material", FieldType::I32, 1);
  col.fix_mask = state("fix_mask", FieldType::U8, 1);  // bit c: velocity component c is prescribed
  col.position = state("position", FieldType::F64, 3);
  col.velocity = state("velocity", FieldType::F64, 3);  // v^{n-1/2}
  col.initial_position = state("initial_position", FieldType::F64, 3);
  col.fix_velocity = state("fix_velocity", FieldType::F64, 3);
  col.mass = state("mass", FieldType::F64, 1);  // lumped, summed over the node's elements on all ranks
  // The depth its penalty spring acted on at the last step, as a contact slave (node_to_segment.hpp).
  col.contact_depth = state("contact_depth", FieldType::F64, 1);
  // Its elastic tangential displacement against the face it touches (friction; node_to_segment.hpp).
  col.contact_stick = state("contact_stick", FieldType::F64, 3);
  col.force = table.add_column("force", FieldType::F64, 3, kScratch);
  // Penalty contact forces on the node (contact/node_to_segment.hpp), summed onto the owner like
  // `force` but kept apart, for the contact energy.
  col.coupling_force = table.add_column("coupling_force", FieldType::F64, 3, kScratch);
  // The forces of the particles tied to the node's faces (contact/tied_offset.hpp), kept apart for
  // the tie work.
  col.tie_force = table.add_column("tie_force", FieldType::F64, 3, kScratch);
  // The share of the tied particles' mass the node carries (clamped shape-function weights), and
  // the body of those particles (-1: none), from the coupling phase.
  col.tied_mass = table.add_column("tied_mass", FieldType::F64, 1, kScratch);
  col.tied_body = table.add_column("tied_body", FieldType::I32, 1, kScratch);
  // How many exposed faces of this rank's elements hold the node (summed onto the owner: > 0 on
  // the contact surface).
  col.surface_faces = table.add_column("surface_faces", FieldType::F64, 1, kScratch);
  col.file_row = table.add_column("file_row", FieldType::I64, 1, kScratch);
}

}  // namespace hvi::fem
