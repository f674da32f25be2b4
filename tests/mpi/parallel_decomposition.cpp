// Ownership and halos (docs/design.md "Parallel design"): after Decomposition::rebuild every item is
// owned by exactly one rank, every item within the interaction radius of an owned item is present
// on that rank (owned or ghost), ghost rows carry their owner's values and a halo bcast refreshes
// them; after the items move, a rebuild migrates them and the same holds; an imbalanced
// distribution is repartitioned. Checked against brute force over all items.
// ranks: 1 2 3
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <random>
#include <set>

#include "hvi/core/field_table.hpp"
#include "hvi/parallel/decomposition.hpp"
#include "test_support.hpp"

namespace {

using hvi::FieldTable;

constexpr std::size_t kItems = 3000;
constexpr double kRadius = 0.12;

struct Table {
  FieldTable table;
  int id, position, value;
  std::size_t n_owned = 0;
  Table() {
    id = table.add_column("id", hvi::FieldType::U64, 1, hvi::kPersistent);
    position = table.add_column("position", hvi::FieldType::F64, 3, hvi::kPersistent);
    value = table.add_column("value", hvi::FieldType::F64, 1, hvi::kScratch);
  }
};

// Every rank generates all items (same seed) and keeps a strided subset: a deliberately poor
// initial distribution.
std::vector<double> all_positions(int seed, double spread) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(0.0, spread);
  std::vector<double> x(3 * kItems);
  for (double& c : x) c = u(rng);
  return x;
}

void fill(Table& t, const std::vector<double>& x, int rank, int size) {
  std::size_t n = 0;
  for (std::size_t i = rank; i < kItems; i += size) ++n;
  t.table.resize(n);
  t.n_owned = n;
  auto id = t.table.get<std::uint64_t>(t.id);
  auto pos = t.table.get<double>(t.position);
  std::size_t k = 0;
  for (std::size_t i = rank; i < kItems; i += size, ++k) {
    id[k] = i;
    for (int c = 0; c < 3; ++c) pos[3 * k + c] = x[3 * i + c];
  }
}

void check_halo(Table& t, const std::vector<double>& x, MPI_Comm comm) {
  const auto id = t.table.get<std::uint64_t>(t.id);
  const auto pos = t.table.get<double>(t.position);
  // Every item owned exactly once.
  std::vector<std::uint64_t> owned(id.begin(), id.begin() + t.n_owned);
  int n = static_cast<int>(owned.size()), total = 0;
  MPI_Allreduce(&n, &total, 1, MPI_INT, MPI_SUM, comm);
  ASSERT_EQ(total, static_cast<int>(kItems));
  std::vector<int> counts(hvi::test::comm_size(comm)), displs(counts.size());
  MPI_Allgather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, comm);
  for (std::size_t r = 1; r < counts.size(); ++r) displs[r] = displs[r - 1] + counts[r - 1];
  std::vector<std::uint64_t> all(kItems);
  MPI_Allgatherv(owned.data(), n, MPI_UINT64_T, all.data(), counts.data(), displs.data(), MPI_UINT64_T, comm);
  std::sort(all.begin(), all.end());
  for (std::size_t i = 0; i < kItems; ++i) ASSERT_EQ(all[i], i);

  // Rows hold the item's current position, and every neighbour within the radius is present.
  std::set<std::uint64_t> present(id.begin(), id.end());
  EXPECT_EQ(present.size(), t.table.rows()) << "an item appears twice on a rank";
  for (std::size_t r = 0; r < t.table.rows(); ++r)
    for (int c = 0; c < 3; ++c) ASSERT_EQ(pos[3 * r + c], x[3 * id[r] + c]);
  for (std::size_t a = 0; a < t.n_owned; ++a)
    for (std::size_t b = 0; b < kItems; ++b) {
      double d2 = 0;
      for (int c = 0; c < 3; ++c) d2 += (pos[3 * a + c] - x[3 * b + c]) * (pos[3 * a + c] - x[3 * b + c]);
      if (d2 < kRadius * kRadius) {
        ASSERT_TRUE(present.count(b)) << "neighbour " << b << " of " << id[a] << " missing";
      }
    }
}

TEST(ParallelDecomposition, OwnershipHalosMigrationAndBalance) {
  const MPI_Comm comm = MPI_COMM_WORLD;
  const int rank = hvi::test::comm_rank(), size = hvi::test::comm_size();
  Table t;
  std::vector<double> x = all_positions(7, 1.0);
  fill(t, x, rank, size);
  hvi::parallel::Decomposition decomposition(comm, 1.1);
  decomposition.rebuild(t.table, t.n_owned, t.position, kRadius, true);
  check_halo(t, x, comm);

  // bcast: ghosts take the owner's value.
  auto refresh = [&]() {
    auto id = t.table.get<std::uint64_t>(t.id);
    auto value = t.table.get<double>(t.value);
    for (std::size_t r = 0; r < t.table.rows(); ++r) value[r] = r < t.n_owned ? 10.0 * static_cast<double>(id[r]) : -1.0;
    decomposition.halo().bcast(t.table, {t.value});
    for (std::size_t r = 0; r < t.table.rows(); ++r) ASSERT_EQ(value[r], 10.0 * static_cast<double>(id[r]));
  };
  refresh();
  // reduce_sum: each ghost adds 1 to its owner; owners end with their number of ghost copies.
  {
    auto value = t.table.get<double>(t.value);
    for (std::size_t r = 0; r < t.table.rows(); ++r) value[r] = r < t.n_owned ? 0.0 : 1.0;
    decomposition.halo().reduce_sum(t.table, {t.value});
    double local_sum = 0.0, copies = static_cast<double>(t.table.rows() - t.n_owned), sum = 0.0, all_copies = 0.0;
    for (std::size_t r = 0; r < t.n_owned; ++r) local_sum += value[r];
    MPI_Allreduce(&local_sum, &sum, 1, MPI_DOUBLE, MPI_SUM, comm);
    MPI_Allreduce(&copies, &all_copies, 1, MPI_DOUBLE, MPI_SUM, comm);
    EXPECT_EQ(sum, all_copies);
    if (size > 1) {
      EXPECT_GT(all_copies, 0.0);
    }
  }

  // Move every item (a shear), rebuild: migration keeps ownership unique and halos complete.
  {
    auto id = t.table.get<std::uint64_t>(t.id);
    auto pos = t.table.get<double>(t.position);
    for (std::size_t i = 0; i < kItems; ++i) x[3 * i] += 0.3 * x[3 * i + 1];
    t.table.resize(t.n_owned);
    for (std::size_t r = 0; r < t.n_owned; ++r) pos[3 * r] = x[3 * id[r]];
  }
  decomposition.rebuild(t.table, t.n_owned, t.position, kRadius, false);
  check_halo(t, x, comm);
  refresh();

  // Pile most items into one corner: the imbalance triggers a repartition, and the balance improves.
  {
    auto id = t.table.get<std::uint64_t>(t.id);
    auto pos = t.table.get<double>(t.position);
    for (std::size_t i = 0; i < kItems; ++i)
      if (i % 5 != 0)
        for (int c = 0; c < 3; ++c) x[3 * i + c] *= 0.3;
    t.table.resize(t.n_owned);
    for (std::size_t r = 0; r < t.n_owned; ++r)
      for (int c = 0; c < 3; ++c) pos[3 * r + c] = x[3 * id[r] + c];
  }
  const auto report = decomposition.rebuild(t.table, t.n_owned, t.position, kRadius, false);
  check_halo(t, x, comm);
  if (size > 1) {
    EXPECT_TRUE(report.repartitioned);
    long long n = static_cast<long long>(t.n_owned), max_n = 0;
    MPI_Allreduce(&n, &max_n, 1, MPI_LONG_LONG, MPI_MAX, comm);
    EXPECT_LT(static_cast<double>(max_n), 1.3 * kItems / size) << "METIS should balance the items";
  }
}

}  // namespace
