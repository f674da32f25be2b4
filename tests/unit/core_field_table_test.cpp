// FieldTable (field_table.hpp): packed records of mixed column types selected by flag masks survive
// a pack/unpack round trip, permute reorders and drops rows, resize zero-fills new rows, and the
// column bookkeeping rejects duplicates, unknown names and wrong types.
#include <gtest/gtest.h>

#include <cstdint>
#include <stdexcept>
#include <vector>

#include "hvi/core/field_table.hpp"

namespace {

using hvi::FieldTable;
using hvi::FieldType;

// Columns of every type, persistent and scratch, with one and several components.
struct Columns {
  int position, id, body, damage, fragment, flags;
};

Columns add_columns(FieldTable& t) {
  Columns c;
  c.position = t.add_column("position", FieldType::F64, 3, hvi::kPersistent);  // 24 bytes
  c.id = t.add_column("id", FieldType::U64, 1, hvi::kPersistent);              // 8
  c.body = t.add_column("body", FieldType::I32, 1, hvi::kPersistent);          // 4
  c.damage = t.add_column("damage", FieldType::F64, 1, hvi::kScratch);         // 8
  c.fragment = t.add_column("fragment", FieldType::I64, 2, hvi::kScratch);     // 16
  c.flags = t.add_column("flags", FieldType::U8, 3, hvi::kPersistent);         // 3
  return c;
}

// Row r holds values derived from r (and a tag), different in every column and component.
void fill(FieldTable& t, const Columns& c, int tag) {
  for (std::size_t r = 0; r < t.rows(); ++r) {
    const double x = tag * 1000.0 + r;
    for (int k = 0; k < 3; ++k) t.get<double>(c.position)[3 * r + k] = x + 0.25 * k;
    t.get<std::uint64_t>(c.id)[r] = (std::uint64_t{1} << 40) + 7 * r + tag;
    t.get<std::int32_t>(c.body)[r] = -static_cast<std::int32_t>(r) - tag;
    t.get<double>(c.damage)[r] = 0.5 * x;
    for (int k = 0; k < 2; ++k) t.get<std::int64_t>(c.fragment)[2 * r + k] = -(std::int64_t{1} << 35) - 3 * r - k - tag;
    for (int k = 0; k < 3; ++k) t.get<std::uint8_t>(c.flags)[3 * r + k] = static_cast<std::uint8_t>(r * 3 + k + tag);
  }
}

// Compares the persistent (and, if asked, scratch) columns of row a of t with row b of u.
void expect_same_row(const FieldTable& t, std::size_t a, const FieldTable& u, std::size_t b, const Columns& c,
                     bool scratch_too) {
  for (int k = 0; k < 3; ++k) EXPECT_EQ(t.get<double>(c.position)[3 * a + k], u.get<double>(c.position)[3 * b + k]);
  EXPECT_EQ(t.get<std::uint64_t>(c.id)[a], u.get<std::uint64_t>(c.id)[b]);
  EXPECT_EQ(t.get<std::int32_t>(c.body)[a], u.get<std::int32_t>(c.body)[b]);
  for (int k = 0; k < 3; ++k) EXPECT_EQ(t.get<std::uint8_t>(c.flags)[3 * a + k], u.get<std::uint8_t>(c.flags)[3 * b + k]);
  if (!scratch_too) return;
  EXPECT_EQ(t.get<double>(c.damage)[a], u.get<double>(c.damage)[b]);
  for (int k = 0; k < 2; ++k) EXPECT_EQ(t.get<std::int64_t>(c.fragment)[2 * a + k], u.get<std::int64_t>(c.fragment)[2 * b + k]);
}

TEST(CoreFieldTable, PackedRowBytesFollowTheMask) {
  FieldTable t;
  add_columns(t);
  EXPECT_EQ(t.packed_row_bytes(hvi::kPersistent), 24u + 8u + 4u + 3u);
  EXPECT_EQ(t.packed_row_bytes(0), 24u + 8u + 4u + 8u + 16u + 3u);  // mask 0: every column
}

TEST(CoreFieldTable, PackUnpackRoundTripOfPersistentColumns) {
  FieldTable source, target;
  const Columns c = add_columns(source);
  add_columns(target);
  source.resize(6);
  fill(source, c, 1);
  target.resize(5);
  fill(target, c, 2);
  const FieldTable before = target;

  const std::vector<std::int32_t> rows = {4, 1, 5};
  hvi::ByteBuffer buffer(3, std::byte{0x5a});  // pack_rows appends after what is there
  source.pack_rows(rows, hvi::kPersistent, buffer);
  ASSERT_EQ(buffer.size(), 3 + rows.size() * source.packed_row_bytes(hvi::kPersistent));
  for (int i = 0; i < 3; ++i) EXPECT_EQ(buffer[i], std::byte{0x5a});

  target.unpack_rows(1, rows.size(), hvi::kPersistent, buffer.data() + 3);
  for (std::size_t i = 0; i < rows.size(); ++i) {
    expect_same_row(target, 1 + i, source, rows[i], c, false);
    // Scratch columns were not selected: untouched.
    EXPECT_EQ(target.get<double>(c.damage)[1 + i], before.get<double>(c.damage)[1 + i]);
    EXPECT_EQ(target.get<std::int64_t>(c.fragment)[2 * (1 + i)], before.get<std::int64_t>(c.fragment)[2 * (1 + i)]);
  }
  // Rows outside [1, 4) untouched.
  expect_same_row(target, 0, before, 0, c, true);
  expect_same_row(target, 4, before, 4, c, true);
}

TEST(CoreFieldTable, PackUnpackRoundTripOfAllColumns) {
  FieldTable source, target;
  const Columns c = add_columns(source);
  add_columns(target);
  source.resize(4);
  fill(source, c, 3);
  target.resize(4);
  hvi::ByteBuffer buffer;
  const std::vector<std::int32_t> rows = {3, 2, 1, 0};
  source.pack_rows(rows, 0, buffer);
  EXPECT_EQ(buffer.size(), 4 * source.packed_row_bytes(0));
  target.unpack_rows(0, 4, 0, buffer.data());
  for (std::size_t i = 0; i < 4; ++i) expect_same_row(target, i, source, 3 - i, c, true);
}

TEST(CoreFieldTable, PermuteReordersAndDrops) {
  FieldTable t;
  const Columns c = add_columns(t);
  t.resize(5);
  fill(t, c, 4);
  const FieldTable before = t;
  const std::vector<std::int32_t> new_to_old = {3, 0, 4};
  t.permute(new_to_old);
  ASSERT_EQ(t.rows(), 3u);
  EXPECT_EQ(t.get<double>(c.position).size(), 9u);
  for (std::size_t i = 0; i < new_to_old.size(); ++i) expect_same_row(t, i, before, new_to_old[i], c, true);
}

TEST(CoreFieldTable, ResizeZeroFillsNewRows) {
  FieldTable t;
  const Columns c = add_columns(t);
  t.resize(4);
  fill(t, c, 5);
  const FieldTable before = t;
  t.resize(2);  // drop two rows, then grow again: the regrown rows must not show the old values
  t.resize(7);
  ASSERT_EQ(t.rows(), 7u);
  for (std::size_t r = 0; r < 2; ++r) expect_same_row(t, r, before, r, c, true);
  for (std::size_t r = 2; r < 7; ++r) {
    for (int k = 0; k < 3; ++k) EXPECT_EQ(t.get<double>(c.position)[3 * r + k], 0.0);
    EXPECT_EQ(t.get<std::uint64_t>(c.id)[r], 0u);
    EXPECT_EQ(t.get<std::int32_t>(c.body)[r], 0);
    EXPECT_EQ(t.get<double>(c.damage)[r], 0.0);
    for (int k = 0; k < 2; ++k) EXPECT_EQ(t.get<std::int64_t>(c.fragment)[2 * r + k], 0);
    for (int k = 0; k < 3; ++k) EXPECT_EQ(t.get<std::uint8_t>(c.flags)[3 * r + k], 0u);
  }
  // A column added to a table with rows gets zero rows of its own.
  const int extra = t.add_column("extra", FieldType::I32, 2, hvi::kScratch);
  ASSERT_EQ(t.get<std::int32_t>(extra).size(), 14u);
  for (const std::int32_t v : t.get<std::int32_t>(extra)) EXPECT_EQ(v, 0);
}

TEST(CoreFieldTable, ColumnBookkeeping) {
  FieldTable t;
  const Columns c = add_columns(t);
  EXPECT_EQ(t.column_count(), 6);
  EXPECT_EQ(t.find("body"), c.body);
  EXPECT_EQ(t.column("flags"), c.flags);
  EXPECT_EQ(t.find("nothing"), -1);
  EXPECT_THROW(t.column("nothing"), std::out_of_range);
  EXPECT_THROW(t.add_column("id", FieldType::F64, 1, hvi::kScratch), std::logic_error);
  EXPECT_THROW(t.get<double>(c.id), std::logic_error);
  EXPECT_EQ(t.info(c.fragment).row_bytes(), 16u);
  EXPECT_EQ(hvi::field_type_size(FieldType::U8), 1u);
  EXPECT_EQ(hvi::field_type_size(FieldType::I32), 4u);
}

}  // namespace
