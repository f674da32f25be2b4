#include "hvi/core/field_table.hpp"

#include <cstring>
#include <stdexcept>

namespace hvi {

std::size_t field_type_size(FieldType type) {
  switch (type) {
    case FieldType::F64: return 8;
    case FieldType::I32: return 4;
    case FieldType::I64: return 8;
    case FieldType::U64: return 8;
    case FieldType::U8: return 1;
  }
  return 0;
}

int FieldTable::add_column(std::string name, FieldType type, int components, unsigned flags) {
  if (find(name) >= 0) throw std::logic_error("FieldTable: duplicate column " + name);
  info_.push_back({std::move(name), type, components, flags});
  data_.emplace_back(rows_ * info_.back().row_bytes());
  return static_cast<int>(info_.size()) - 1;
}

int FieldTable::find(std::string_view name) const {
  for (std::size_t c = 0; c < info_.size(); ++c)
    if (info_[c].name == name) return static_cast<int>(c);
  return -1;
}

int FieldTable::column(std::string_view name) const {
  const int c = find(name);
  if (c < 0) throw std::out_of_range("FieldTable: no column " + std::string(name));
  return c;
}

void FieldTable::resize(std::size_t rows) {
  for (std::size_t c = 0; c < info_.size(); ++c) data_[c].resize(rows * info_[c].row_bytes());
  rows_ = rows;
}

void FieldTable::check_type(int column, FieldType type) const {
  if (info_[column].type != type)
    throw std::logic_error("FieldTable: column " + info_[column].name + " accessed with the wrong type");
}

std::size_t FieldTable::packed_row_bytes(unsigned mask) const {
  std::size_t bytes = 0;
  for (int c = 0; c < column_count(); ++c)
    if (selected(c, mask)) bytes += info_[c].row_bytes();
  return bytes;
}

void FieldTable::pack_rows(std::span<const std::int32_t> rows, unsigned mask, ByteBuffer& out) const {
  const std::size_t record = packed_row_bytes(mask);
  const std::size_t start = out.size();
  out.resize(start + rows.size() * record);
  std::size_t offset = 0;  // of this column inside a record
  for (int c = 0; c < column_count(); ++c) {
    if (!selected(c, mask)) continue;
    const std::size_t bytes = info_[c].row_bytes();
    const std::byte* src = data_[c].data();
    std::byte* dst = out.data() + start + offset;
    for (std::size_t i = 0; i < rows.size(); ++i)
      std::memcpy(dst + i * record, src + static_cast<std::size_t>(rows[i]) * bytes, bytes);
    offset += bytes;
  }
}

void FieldTable::unpack_rows(std::size_t first, std::size_t count, unsigned mask, const std::byte* records) {
  const std::size_t record = packed_row_bytes(mask);
  std::size_t offset = 0;
  for (int c = 0; c < column_count(); ++c) {
    if (!selected(c, mask)) continue;
    const std::size_t bytes = info_[c].row_bytes();
    std::byte* dst = data_[c].data() + first * bytes;
    for (std::size_t i = 0; i < count; ++i) std::memcpy(dst + i * bytes, records + i * record + offset, bytes);
    offset += bytes;
  }
}

void FieldTable::keep_rows(std::span<const std::int32_t> kept) {
  for (std::size_t c = 0; c < info_.size(); ++c) {
    const std::size_t bytes = info_[c].row_bytes();
    std::byte* data = data_[c].data();
    // kept[i] >= i, so copying forward never overwrites a row still to be kept.
    for (std::size_t i = 0; i < kept.size(); ++i)
      if (static_cast<std::size_t>(kept[i]) != i)
        std::memcpy(data + i * bytes, data + static_cast<std::size_t>(kept[i]) * bytes, bytes);
    data_[c].resize(kept.size() * bytes);
  }
  rows_ = kept.size();
}

void FieldTable::permute(std::span<const std::int32_t> new_to_old) {
  std::vector<std::byte> buffer;
  for (std::size_t c = 0; c < info_.size(); ++c) {
    const std::size_t bytes = info_[c].row_bytes();
    buffer.resize(new_to_old.size() * bytes);
    const std::byte* src = data_[c].data();
    for (std::size_t i = 0; i < new_to_old.size(); ++i)
      std::memcpy(buffer.data() + i * bytes, src + static_cast<std::size_t>(new_to_old[i]) * bytes, bytes);
    data_[c].swap(buffer);
  }
  rows_ = new_to_old.size();
}

}  // namespace hvi
