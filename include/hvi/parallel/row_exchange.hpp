#pragma once
// Moving rows of a FieldTable between ranks (Cabana's Distributor/migrate, docs/design.md "Code style"): one
// all-to-all of packed rows. Receivers get rows grouped by source rank, each group in the order the
// sender listed them. (The repeated owner -> ghost updates use PetscSF plans: halo_plan.hpp.)
#include <mpi.h>

#include <cstdint>
#include <span>
#include <vector>

#include "hvi/core/field_table.hpp"

namespace hvi::parallel {

struct SendEntry {
  std::int32_t row;
  std::int32_t rank;
};

struct Delivery {
  ByteBuffer records;                      // packed rows as received, in (source rank, source row) order
  std::vector<std::int32_t> source_rank;   // per received row
  std::vector<std::int32_t> source_row;    // per received row: its row on the source rank
  std::size_t count() const { return source_rank.size(); }
};

// Sends table rows entries[i].row to entries[i].rank (a row may be listed for several ranks).
// Collective. The columns selected by `mask` are packed (FieldTable::pack_rows).
Delivery deliver_rows(const FieldTable& table, std::span<const SendEntry> entries, unsigned mask, MPI_Comm comm);

// Replaces the table's rows [0, n) by the rows other ranks (and this one) send here: row i goes to
// rank destination[i]. The rows that stay come first, in their order and with all their columns;
// then the arriving rows, grouped by source rank, with their persistent columns (scratch zero).
void migrate_rows(FieldTable& table, std::size_t n, std::span<const std::int32_t> destination, MPI_Comm comm);

}  // namespace hvi::parallel
