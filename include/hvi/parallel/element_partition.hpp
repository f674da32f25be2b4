#pragma once
// Ownership of a hexahedral mesh (docs/design.md "Parallel design"). The mesh is Lagrangian: its
// connectivity never changes, so it is partitioned once, on its element graph, not on spatial work
// cells (which suit particles that move past each other). METIS cuts the dual graph whose edges are
// shared faces (4 common nodes), so few elements touch the partition boundary and few nodes need
// ghost copies. Nodes go to the lowest rank among the ranks of their elements.
//
// The inputs are global: element e (its global id) has nodes connectivity[8 e .. 8 e + 7] (global
// node ids, 0 .. n_nodes - 1). Every rank passes the same arrays and gets the same answer.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

namespace hvi::parallel {

// The rank of each element. METIS runs on rank 0 (seeded, so the same mesh and rank count always
// give the same partition, also on restart) and the result is broadcast. Collective.
std::vector<std::int32_t> partition_elements(std::span<const std::int64_t> connectivity, std::int64_t n_nodes,
                                             MPI_Comm comm);

// The rank of each node: the lowest element rank among the elements that hold it (-1: in none).
std::vector<std::int32_t> node_owners(std::span<const std::int64_t> connectivity,
                                      std::span<const std::int32_t> element_rank, std::int64_t n_nodes);

}  // namespace hvi::parallel
