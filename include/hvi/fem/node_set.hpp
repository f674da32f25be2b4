#pragma once
// The nodes of the hexahedral elements: one FieldTable row per node, owned rows [0, n_owned) first,
// then ghost copies of the nodes of owned elements that another rank owns (docs/design.md "Data",
// "Parallel design"). Nodes are integrated like particles (central difference, thesis 3.2.11):
// x^n and v^{n-1/2} are the state, the lumped mass (3.2.12) and the force of the last element pass
// give the acceleration.
#include <cstddef>
#include <cstdint>
#include <span>

#include "hvi/core/field_table.hpp"

namespace hvi::fem {

struct NodeColumns {
  // State (persistent: migrates with the row, delivered to ghosts, checkpointed)
  int id, body, material, fix_mask;
  int position, velocity, initial_position, fix_velocity, mass, contact_depth, contact_stick;
  // Per-step scratch: the internal force of the element pass, the penalty contact force and the
  // tied particles' force, summed onto the owner; the mass of the particles tied to the node and
  // their body; the count of exposed faces at the node
  int force, coupling_force, tie_force, tied_mass, tied_body, surface_faces;
  // The node's row in field outputs (set once by the driver: the distribution never changes)
  int file_row;
};

class NodeSet {
 public:
  NodeSet();

  FieldTable table;
  NodeColumns col;
  std::size_t n_owned = 0;

  std::size_t n_total() const { return table.rows(); }
  std::span<double> f64(int column) { return table.get<double>(column); }
  std::span<const double> f64(int column) const { return table.get<double>(column); }
  std::span<std::int32_t> i32(int column) { return table.get<std::int32_t>(column); }
  std::span<const std::int32_t> i32(int column) const { return table.get<std::int32_t>(column); }
  std::span<std::uint8_t> u8(int column) { return table.get<std::uint8_t>(column); }
  std::span<const std::uint8_t> u8(int column) const { return table.get<std::uint8_t>(column); }
  std::span<std::uint64_t> id() { return table.get<std::uint64_t>(col.id); }
  std::span<const std::uint64_t> id() const { return table.get<std::uint64_t>(col.id); }
};

}  // namespace hvi::fem
