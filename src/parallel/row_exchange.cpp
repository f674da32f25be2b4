#include "hvi/parallel/row_exchange.hpp"

#include <algorithm>
#include <numeric>


namespace hvi::parallel {

namespace {

MPI_Datatype byte_record_type(std::size_t bytes) {
  MPI_Datatype type;
  MPI_Type_contiguous(static_cast<int>(std::max<std::size_t>(bytes, 1)), MPI_BYTE, &type);
  MPI_Type_commit(&type);
  return type;
}

std::vector<int> exclusive_offsets(const std::vector<int>& counts) {
  std::vector<int> offsets(counts.size(), 0);
  std::exclusive_scan(counts.begin(), counts.end(), offsets.begin(), 0);
  return offsets;
}

}  // namespace

// One all-to-all of packed rows, grouped by destination in their listed order. (A PetscSF with one
// leaf per row did the same 3-5 times slower: it unpacks the byte records one leaf at a time.)
Delivery deliver_rows(const FieldTable& table, std::span<const SendEntry> entries, unsigned mask, MPI_Comm comm) {
  int size = 1;
  MPI_Comm_size(comm, &size);
  std::vector<int> count_to(size, 0), count_from(size, 0);
  for (const SendEntry& e : entries) ++count_to[e.rank];
  MPI_Alltoall(count_to.data(), 1, MPI_INT, count_from.data(), 1, MPI_INT, comm);
  const std::vector<int> send_at = exclusive_offsets(count_to), recv_at = exclusive_offsets(count_from);

  std::vector<std::int32_t> rows(entries.size());
  std::vector<int> next = send_at;
  for (const SendEntry& e : entries) rows[next[e.rank]++] = e.row;
  ByteBuffer send_records;
  table.pack_rows(rows, mask, send_records);
  const std::size_t record = table.packed_row_bytes(mask);

  const std::size_t received = static_cast<std::size_t>(std::accumulate(count_from.begin(), count_from.end(), 0));
  Delivery delivery;
  delivery.records.resize(received * record);
  delivery.source_row.resize(received);
  delivery.source_rank.resize(received);
  if (record > 0) {
    MPI_Datatype unit = byte_record_type(record);
    MPI_Alltoallv(send_records.data(), count_to.data(), send_at.data(), unit, delivery.records.data(), count_from.data(),
                  recv_at.data(), unit, comm);
    MPI_Type_free(&unit);
  }
  MPI_Alltoallv(rows.data(), count_to.data(), send_at.data(), MPI_INT32_T, delivery.source_row.data(), count_from.data(),
                recv_at.data(), MPI_INT32_T, comm);
  std::size_t k = 0;
  for (int r = 0; r < size; ++r)
    for (int i = 0; i < count_from[r]; ++i) delivery.source_rank[k++] = r;
  return delivery;
}

void migrate_rows(FieldTable& table, std::size_t n, std::span<const std::int32_t> destination, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  // Rows that stay are compacted in place; only the others are packed and sent (after a rebuild
  // most rows stay).
  std::vector<SendEntry> leaving;
  std::vector<std::int32_t> staying;
  for (std::size_t i = 0; i < n; ++i) {
    if (destination[i] == rank)
      staying.push_back(static_cast<std::int32_t>(i));
    else
      leaving.push_back({static_cast<std::int32_t>(i), destination[i]});
  }
  const Delivery delivery = deliver_rows(table, leaving, kPersistent, comm);
  table.keep_rows(staying);  // (rows beyond n, ghosts, go too)
  table.resize(staying.size() + delivery.count());  // scratch columns of the arriving rows start at zero
  table.unpack_rows(staying.size(), delivery.count(), kPersistent, delivery.records.data());
}

}  // namespace hvi::parallel
