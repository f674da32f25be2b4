#pragma once
// Structure-of-arrays storage with named columns (docs/design.md "Data"). Rows are items (particles);
// owned rows come first, ghosts after them. parallel/ moves rows and columns by name without knowing
// what they mean; physics code fetches typed spans once per phase.
#include <cstddef>
#include <cstdint>
#include <memory>
#include <span>
#include <string>
#include <string_view>
#include <utility>
#include <vector>

namespace hvi {

enum class FieldType : std::uint8_t { F64, I32, I64, U64, U8 };

std::size_t field_type_size(FieldType type);

template <class T> constexpr FieldType field_type_of();
template <> constexpr FieldType field_type_of<double>() { return FieldType::F64; }
template <> constexpr FieldType field_type_of<std::int32_t>() { return FieldType::I32; }
template <> constexpr FieldType field_type_of<std::int64_t>() { return FieldType::I64; }
template <> constexpr FieldType field_type_of<std::uint64_t>() { return FieldType::U64; }
template <> constexpr FieldType field_type_of<std::uint8_t>() { return FieldType::U8; }

// What a column is for. Persistent columns are the state: they migrate with their row and go into
// checkpoints. Scratch columns are recomputed every step and are only resized.
enum ColumnFlags : unsigned { kScratch = 0u, kPersistent = 1u };

struct ColumnInfo {
  std::string name;
  FieldType type;
  int components;
  unsigned flags;
  std::size_t row_bytes() const { return field_type_size(type) * static_cast<std::size_t>(components); }
};

// Bytes that are written before they are read (packed rows, receive buffers): resize() leaves them
// uninitialised, which for the hundreds of MB a migration packs saves zeroing fresh pages.
template <class T>
struct DefaultInitAllocator : std::allocator<T> {
  template <class U>
  struct rebind {
    using other = DefaultInitAllocator<U>;
  };
  DefaultInitAllocator() = default;
  template <class U>
  DefaultInitAllocator(const DefaultInitAllocator<U>&) noexcept {}
  template <class U>
  void construct(U* p) noexcept {
    ::new (static_cast<void*>(p)) U;
  }
  template <class U, class... Args>
  void construct(U* p, Args&&... args) {
    ::new (static_cast<void*>(p)) U(std::forward<Args>(args)...);
  }
};
using ByteBuffer = std::vector<std::byte, DefaultInitAllocator<std::byte>>;

class FieldTable {
 public:
  // Adds a column and returns its handle. Names are unique.
  int add_column(std::string name, FieldType type, int components, unsigned flags);
  int find(std::string_view name) const;  // -1 when absent
  int column(std::string_view name) const; // throws std::out_of_range when absent
  int column_count() const { return static_cast<int>(info_.size()); }
  const ColumnInfo& info(int column) const { return info_[column]; }

  std::size_t rows() const { return rows_; }
  void resize(std::size_t rows);  // new rows are zero

  template <class T>
  std::span<T> get(int column) {
    check_type(column, field_type_of<T>());
    return {reinterpret_cast<T*>(data_[column].data()), rows_ * info_[column].components};
  }
  template <class T>
  std::span<const T> get(int column) const {
    check_type(column, field_type_of<T>());
    return {reinterpret_cast<const T*>(data_[column].data()), rows_ * info_[column].components};
  }
  void* raw(int column) { return data_[column].data(); }
  const void* raw(int column) const { return data_[column].data(); }

  // Bytes of one row over the columns whose flags contain `mask` (all columns for mask 0).
  std::size_t packed_row_bytes(unsigned mask) const;
  // Appends rows[i] of the selected columns to `out`, one packed record per entry.
  void pack_rows(std::span<const std::int32_t> rows, unsigned mask, ByteBuffer& out) const;
  // Overwrites rows [first, first + count) of the selected columns from packed records.
  void unpack_rows(std::size_t first, std::size_t count, unsigned mask, const std::byte* records);
  // Reorders rows [0, new_to_old.size()): new row i takes old row new_to_old[i]; rows beyond are dropped.
  void permute(std::span<const std::int32_t> new_to_old);
  // Keeps rows kept[0] < kept[1] < ... as rows 0, 1, ...; the others are dropped. In place: the
  // columns keep their memory, so growing the table again (arriving rows, ghosts) reallocates
  // nothing while it fits.
  void keep_rows(std::span<const std::int32_t> kept);

 private:
  void check_type(int column, FieldType type) const;
  bool selected(int column, unsigned mask) const { return mask == 0 || (info_[column].flags & mask) != 0; }
  std::vector<ColumnInfo> info_;
  std::vector<std::vector<std::byte>> data_;
  std::size_t rows_ = 0;
};

}  // namespace hvi
