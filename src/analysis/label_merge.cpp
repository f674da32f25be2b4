#include "label_merge.hpp"

#include <limits>

#include "hvi/core/field_table.hpp"

namespace hvi::analysis::detail {

int merge_labels_across_ranks(const parallel::HaloPlan& halo, std::span<const std::int32_t> component,
                              std::vector<std::uint64_t>& label, MPI_Comm comm) {
  const std::size_t n_owned = halo.n_owned(), n_rows = n_owned + halo.n_ghost();
  constexpr std::uint64_t kNone = std::numeric_limits<std::uint64_t>::max();
  long long ghosts = static_cast<long long>(halo.n_ghost());
  MPI_Allreduce(MPI_IN_PLACE, &ghosts, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (ghosts == 0) return 0;  // one rank, or ranks that share no neighbours: the labels are global

  // The owned rows other ranks hold as ghosts: only their labels need refreshing between rounds.
  std::vector<std::int32_t> exported;
  {
    FieldTable marks;
    const int ghost_copies = marks.add_column("ghost_copies", FieldType::F64, 1, kScratch);
    marks.resize(n_rows);
    auto copies = marks.get<double>(ghost_copies);
    for (std::size_t g = n_owned; g < n_rows; ++g) copies[g] = 1.0;
    halo.reduce_sum(marks, {ghost_copies});
    for (std::size_t r = 0; r < n_owned; ++r)
      if (copies[r] > 0.0) exported.push_back(static_cast<std::int32_t>(r));
  }

  // The halo moves columns of a table laid out like the caller's (owned rows, then ghosts); this
  // one holds only the labels.
  FieldTable rows;
  const int row_label = rows.add_column("label", FieldType::U64, 1, kScratch);
  rows.resize(n_rows);
  auto labels = rows.get<std::uint64_t>(row_label);
  for (std::size_t r = 0; r < n_owned; ++r) labels[r] = component[r] >= 0 ? label[component[r]] : kNone;
  int rounds = 0;
  for (;;) {
    halo.bcast(rows, {row_label});
    ++rounds;
    int changed = 0;
    for (std::size_t g = n_owned; g < n_rows; ++g) {
      const std::int32_t c = component[g];
      if (c >= 0 && labels[g] < label[c]) {
        label[c] = labels[g];
        changed = 1;
      }
    }
    MPI_Allreduce(MPI_IN_PLACE, &changed, 1, MPI_INT, MPI_LOR, comm);
    if (!changed) return rounds;
    for (const std::int32_t r : exported)
      if (component[r] >= 0) labels[r] = label[component[r]];
  }
}

}  // namespace hvi::analysis::detail
