#pragma once
// The checksum hvi stores with every dataset it writes (docs/output.md "Checksums"), so that a file
// damaged after it was written (a flipped bit, a bad copy, another program's write) is refused
// instead of read as data. It is the wrap-around sum over the rows of a 64-bit hash of each row's
// bytes and its global row index: any rank's share of rows sums alone, and the shares add up to the
// same value on any rank count and in any order.
#include <cstdint>
#include <cstring>
#include <span>

namespace hvi::io {

// splitmix64's finaliser: every input bit reaches every output bit.
constexpr std::uint64_t mix64(std::uint64_t x) {
  x ^= x >> 30;
  x *= 0xbf58476d1ce4e5b9ull;
  x ^= x >> 27;
  x *= 0x94d049bb133111ebull;
  x ^= x >> 31;
  return x;
}

// The hash of one row (`bytes` long) at global index `row`, eight bytes at a time.
inline std::uint64_t row_hash(const unsigned char* data, std::size_t bytes, std::uint64_t row) {
  std::uint64_t h = mix64(row + 0x9e3779b97f4a7c15ull);
  std::size_t i = 0;
  for (; i + 8 <= bytes; i += 8) {
    std::uint64_t word;
    std::memcpy(&word, data + i, 8);
    h = mix64(h ^ word);
  }
  if (i < bytes) {
    std::uint64_t word = 0;
    std::memcpy(&word, data + i, bytes - i);
    h = mix64(h ^ word ^ (static_cast<std::uint64_t>(bytes - i) << 56));
  }
  return h;
}

// The sum over rows [first_row, first_row + values.size() / ncomp) held in `values`.
template <class T>
std::uint64_t rows_checksum(std::span<const T> values, int ncomp, std::int64_t first_row) {
  const std::size_t row_bytes = sizeof(T) * static_cast<std::size_t>(ncomp);
  const std::size_t rows = values.size() / static_cast<std::size_t>(ncomp);
  const auto* data = reinterpret_cast<const unsigned char*>(values.data());
  std::uint64_t sum = 0;
  for (std::size_t r = 0; r < rows; ++r)
    sum += row_hash(data + r * row_bytes, row_bytes, static_cast<std::uint64_t>(first_row) + r);
  return sum;
}

}  // namespace hvi::io
