// Collective HDF5 files: rows of every element type written by ranks with different counts (one
// of them none) and read back whole and in pieces, attributes, blobs, errors that every rank
// throws alike, and the checksums that refuse a damaged file.
// ranks: 1 2 3
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <array>
#include <cmath>
#include <cstdio>
#include <string>
#include <type_traits>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/io/checkpoint.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/io/row_checksum.hpp"
#include "test_support.hpp"

namespace {

using hvi::InputError;
using hvi::io::H5File;

// Unique per test and per rank count, so that ctest may run np1/np2/np3 side by side.
std::string scratch() {
  const auto* info = ::testing::UnitTest::GetInstance()->current_test_info();
  std::string name = std::string(info->test_suite_name()) + "_" + info->name();
  for (char& c : name) {
    if (c == '/') c = '_';
  }
  return hvi::test::scratch_dir("io_h5file_np" + std::to_string(hvi::test::comm_size()) + "_" + name);
}

// Rank r owns rows [first_row(r), first_row(r) + rows_on(r)): 3, 0, 5, 3, 0, 5, ...
std::int64_t rows_on(int rank) { return std::array<std::int64_t, 3>{3, 0, 5}[rank % 3]; }
std::int64_t first_row(int rank) {
  std::int64_t first = 0;
  for (int r = 0; r < rank; ++r) first += rows_on(r);
  return first;
}
std::int64_t total_rows() { return first_row(hvi::test::comm_size()); }

// A value per (row, component) that uses the type's range: negative, above 2^32, fractional.
template <class T>
T value_at(std::int64_t row, int component) {
  const std::int64_t n = row * 1000 + component;
  if constexpr (std::is_floating_point_v<T>) return static_cast<T>(row * 1.5 + component * 0.25 - 7.0);
  else if constexpr (std::is_same_v<T, std::int64_t>) return -n - (std::int64_t{1} << 40);
  else if constexpr (std::is_same_v<T, std::uint64_t>)
    return (std::uint64_t{1} << 63) + static_cast<std::uint64_t>(n);
  else if constexpr (std::is_same_v<T, std::int32_t>) return static_cast<std::int32_t>(-n);
  else return static_cast<T>((row * 7 + component * 3) % 256);
}

template <class T>
std::vector<T> rows_from(std::int64_t first, std::int64_t count, int ncomp) {
  std::vector<T> values;
  for (std::int64_t row = first; row < first + count; ++row) {
    for (int c = 0; c < ncomp; ++c) values.push_back(value_at<T>(row, c));
  }
  return values;
}

// Points fd 2 at a file while alive, to check that HDF5 printed no error stack.
class CapturedStderr {
 public:
  explicit CapturedStderr(const std::string& path) : path_(path) {
    std::fflush(stderr);
    saved_ = dup(2);
    std::FILE* file = std::fopen(path.c_str(), "w");
    dup2(fileno(file), 2);
    std::fclose(file);
  }
  ~CapturedStderr() { restore(); }
  std::string text() {
    restore();
    std::string text;
    if (std::FILE* file = std::fopen(path_.c_str(), "r")) {
      for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) text += static_cast<char>(c);
      std::fclose(file);
    }
    return text;
  }

 private:
  void restore() {
    if (saved_ < 0) return;
    std::fflush(stderr);
    dup2(saved_, 2);
    ::close(saved_);
    saved_ = -1;
  }
  std::string path_;
  int saved_ = -1;
};

template <class T>
class H5FileRows : public ::testing::Test {};
using ElementTypes = ::testing::Types<double, float, std::int64_t, std::uint64_t, std::int32_t, std::uint8_t>;
TYPED_TEST_SUITE(H5FileRows, ElementTypes);

TYPED_TEST(H5FileRows, EveryRankReadsWhatEveryRankWrote) {
  using T = TypeParam;
  const std::string path = scratch() + "/rows.h5";
  const int rank = hvi::test::comm_rank();
  const std::int64_t total = total_rows();
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    for (const int ncomp : {1, 3}) {
      const std::vector<T> local = rows_from<T>(first_row(rank), rows_on(rank), ncomp);
      file.write_rows<T>("/particles/values_" + std::to_string(ncomp), local, ncomp);
    }
    file.close();
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  for (const int ncomp : {1, 3}) {
    const std::string dataset = "/particles/values_" + std::to_string(ncomp);
    SCOPED_TRACE(dataset);
    EXPECT_EQ(file.rows(dataset), total);
    EXPECT_EQ(file.components(dataset), ncomp);
    EXPECT_EQ(file.read_rows<T>(dataset, 0, total), rows_from<T>(0, total, ncomp));
    // Each rank its own range: the tail, nothing (past the end), a middle piece.
    const std::int64_t first = rank % 3 == 0 ? total - 2 : rank % 3 == 1 ? total : 1;
    const std::int64_t count = rank % 3 == 0 ? 2 : rank % 3 == 1 ? 0 : total - 2;
    EXPECT_EQ(file.read_rows<T>(dataset, first, count), rows_from<T>(first, count, ncomp));
  }
}

TEST(H5File, ZeroRowsOnEveryRankMakeAnEmptyDataset) {
  const std::string path = scratch() + "/empty.h5";
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<double>("/mesh/node_position", {}, 3);
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(file.rows("/mesh/node_position"), 0);
  EXPECT_EQ(file.components("/mesh/node_position"), 3);
  EXPECT_TRUE(file.read_rows<double>("/mesh/node_position", 0, 0).empty());
}

TEST(H5File, RowsOnTheLastRankOnly) {
  const std::string path = scratch() + "/last.h5";
  const int size = hvi::test::comm_size();
  const bool last = hvi::test::comm_rank() == size - 1;
  const std::vector<std::int32_t> local =
      last ? std::vector<std::int32_t>{4, 5, 6} : std::vector<std::int32_t>{};
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<std::int32_t>("/particles/rank", local);
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(file.read_rows<std::int32_t>("/particles/rank", 0, 3), (std::vector<std::int32_t>{4, 5, 6}));
}

TEST(H5File, ExclusiveRowOffsetCountsTheRowsOfLowerRanks) {
  const int rank = hvi::test::comm_rank();
  EXPECT_EQ(hvi::io::exclusive_row_offset(rank + 1, MPI_COMM_WORLD), rank * (rank + 1) / 2);
}

TEST(H5File, AttributesRoundTrip) {
  const std::string path = scratch() + "/attributes.h5";
  const std::int64_t big = (std::int64_t{1} << 40) + 3;
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<std::uint64_t>("/particles/id", std::vector<std::uint64_t>{1, 2});
    file.write_attribute("/", "time", 0.1);
    file.write_attribute("/", "step", big);
    file.write_attribute("/", "ranks", hvi::test::comm_size());
    file.write_attribute("/", "hvi_version", std::string("0.1.0"));
    file.write_attribute("/", "title", std::string("plate & rod, \"Ünïcode\""));
    file.write_attribute("/", "empty", std::string());
    file.write_attribute("/", "step", std::int64_t{-7});  // replaces the first value
    file.write_attribute("/particles/id", "units", std::string("1"));
    file.write_attribute("/deck/sources", "count", 2);  // makes the groups
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(file.read_attribute_double("/", "time"), 0.1);
  EXPECT_EQ(file.read_attribute_int64("/", "step"), -7);
  EXPECT_EQ(file.read_attribute_int64("/", "ranks"), hvi::test::comm_size());
  EXPECT_EQ(file.read_attribute_double("/", "ranks"), hvi::test::comm_size());
  EXPECT_EQ(file.read_attribute_string("/", "hvi_version"), "0.1.0");
  EXPECT_EQ(file.read_attribute_string("/", "title"), "plate & rod, \"Ünïcode\"");
  EXPECT_EQ(file.read_attribute_string("/", "empty"), "");
  EXPECT_EQ(file.read_attribute_string("/particles/id", "units"), "1");
  EXPECT_EQ(file.read_attribute_int64("/deck/sources", "count"), 2);
  EXPECT_TRUE(file.exists("/deck/sources"));
  EXPECT_TRUE(file.has_attribute("/", "time"));
  EXPECT_FALSE(file.has_attribute("/", "missing"));
  EXPECT_FALSE(file.has_attribute("/nowhere", "time"));
  EXPECT_THROW(file.read_attribute_double("/", "missing"), InputError);
  EXPECT_THROW(file.read_attribute_double("/", "hvi_version"), InputError);
  EXPECT_THROW(file.read_attribute_int64("/", "time"), InputError);
  EXPECT_THROW(file.read_attribute_string("/", "time"), InputError);
}

TEST(H5File, BlobHoldsRankZerosBytes) {
  const std::string path = scratch() + "/blob.h5";
  std::string bytes(5000, '\0');
  for (std::size_t i = 0; i < bytes.size(); ++i) bytes[i] = static_cast<char>((i * 31) % 256);
  // Only rank 0's bytes count; the others pass something else to show that.
  const std::string mine = hvi::test::comm_rank() == 0 ? bytes : std::string("ignored");
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_blob("/deck/main.toml", mine);
    file.write_blob("/deck/empty.toml", "");
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(file.read_blob("/deck/main.toml"), bytes);
  EXPECT_EQ(file.read_blob("/deck/empty.toml"), "");
}

TEST(H5File, MovedAndClosedFiles) {
  const std::string path = scratch() + "/moved.h5";
  H5File first = H5File::create(path, MPI_COMM_WORLD);
  H5File second = std::move(first);
  second.write_rows<double>("/a", std::vector<double>{1.0});
  first = std::move(second);
  first.close();
  first.close();  // idempotent
  EXPECT_THROW(first.rows("/a"), std::logic_error);
  const H5File reopened = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(reopened.rows("/a"), hvi::test::comm_size());
}

TEST(H5File, MissingOrForeignFilesAreInputErrorsOnEveryRank) {
  const std::string dir = scratch();
  const std::string text_file = dir + "/deck.toml";
  hvi::test::write_text_file(text_file, "[run]\nend_time = 1.0\n");
  CapturedStderr captured(dir + "/stderr_" + std::to_string(hvi::test::comm_rank()) + ".txt");
  for (const std::string& path : {dir + "/missing.h5", text_file}) {
    try {
      H5File::open_read(path, MPI_COMM_WORLD);
      ADD_FAILURE() << path << " opened";
    } catch (const InputError& error) {
      EXPECT_EQ(error.message(), path + ": cannot open HDF5 file");
    }
  }
  EXPECT_EQ(captured.text(), "");
}

TEST(H5File, MissingObjectsAreReportedWithoutHdf5Noise) {
  const std::string dir = scratch();
  const std::string path = dir + "/objects.h5";
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<std::uint64_t>("/particles/id", std::vector<std::uint64_t>{7});
  }
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  CapturedStderr captured(dir + "/stderr_" + std::to_string(hvi::test::comm_rank()) + ".txt");
  EXPECT_TRUE(file.exists("/"));
  EXPECT_TRUE(file.exists("/particles"));
  EXPECT_TRUE(file.exists("/particles/id"));
  EXPECT_TRUE(file.exists("particles/id"));
  EXPECT_FALSE(file.exists("/mesh"));
  EXPECT_FALSE(file.exists("/mesh/node_id"));
  EXPECT_FALSE(file.exists("/particles/id/deeper"));
  try {
    file.read_rows<double>("/particles/velocity", 0, 0);
    ADD_FAILURE() << "read a missing dataset";
  } catch (const InputError& error) {
    EXPECT_EQ(error.message(), path + ": no dataset '/particles/velocity'");
  }
  EXPECT_THROW(file.rows("/mesh/node_id"), InputError);
  EXPECT_THROW(file.components("/particles/id/deeper"), InputError);
  EXPECT_THROW(file.read_blob("/deck/main.toml"), InputError);
  EXPECT_THROW(file.rows("/particles"), InputError);  // a group, not a dataset
  // One row per rank; only the last rank asks for one too many, yet every rank throws.
  const int size = hvi::test::comm_size();
  const bool last = hvi::test::comm_rank() == size - 1;
  EXPECT_THROW(file.read_rows<std::uint64_t>("/particles/id", 0, last ? size + 1 : 1), InputError);
  EXPECT_EQ(captured.text(), "");
}

TEST(H5File, BadWritesThrowOnEveryRank) {
  const std::string dir = scratch();
  EXPECT_THROW(H5File::create(dir + "/no/such/dir/out.h5", MPI_COMM_WORLD), std::runtime_error);
  H5File file = H5File::create(dir + "/bad.h5", MPI_COMM_WORLD);
  file.write_rows<double>("/particles/mass", std::vector<double>{1.0});
  try {
    file.write_rows<double>("/particles/mass", std::vector<double>{1.0});
    ADD_FAILURE() << "wrote a dataset twice";
  } catch (const std::runtime_error& error) {
    EXPECT_NE(std::string(error.what()).find(dir + "/bad.h5: cannot create dataset '/particles/mass'"),
              std::string::npos)
        << error.what();
  }
  // The last rank passes 3-component rows, the others 1-component (or, alone, a partial row).
  const bool last = hvi::test::comm_rank() == hvi::test::comm_size() - 1;
  const int ncomp = last ? 3 : 1;
  const std::vector<double> values(last && hvi::test::comm_size() == 1 ? 4 : 3, 0.0);
  EXPECT_THROW(file.write_rows<double>("/particles/velocity", values, ncomp), std::runtime_error);
  // The file is still usable afterwards.
  file.write_rows<double>("/particles/density", std::vector<double>{2.0});
  file.close();
}


// ---- checksums (io/row_checksum.hpp) ----

// Rank 0 changes one byte of the first place in `path` where `pattern` occurs; every rank waits.
void damage_first(const std::string& path, const std::vector<unsigned char>& pattern) {
  if (hvi::test::comm_rank() == 0) {
    std::FILE* file = std::fopen(path.c_str(), "r+b");
    ASSERT_NE(file, nullptr);
    std::vector<unsigned char> bytes;
    for (int c = std::fgetc(file); c != EOF; c = std::fgetc(file)) bytes.push_back(static_cast<unsigned char>(c));
    const auto at = std::search(bytes.begin(), bytes.end(), pattern.begin(), pattern.end());
    ASSERT_NE(at, bytes.end()) << "pattern not in " << path;
    std::fseek(file, static_cast<long>(at - bytes.begin()) + 3, SEEK_SET);
    std::fputc(at[3] ^ 0x01, file);  // one bit of the fourth byte
    std::fclose(file);
  }
  MPI_Barrier(MPI_COMM_WORLD);
}

template <class T>
std::vector<unsigned char> bytes_of(const std::vector<T>& values) {
  const auto* data = reinterpret_cast<const unsigned char*>(values.data());
  return {data, data + values.size() * sizeof(T)};
}

TEST(H5FileChecksum, IsTheSameOnAnyRankCount) {
  // The stored checksum is the sum over all rows whatever the ranks' shares: computed here from the
  // whole table in one piece, it must match on 1, 2 and 3 ranks alike.
  const std::string path = scratch() + "/checksum.h5";
  const int rank = hvi::test::comm_rank();
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<double>("/values", rows_from<double>(first_row(rank), rows_on(rank), 3), 3);
    file.close();
  }
  const std::vector<double> whole = rows_from<double>(0, total_rows(), 3);
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  EXPECT_EQ(static_cast<std::uint64_t>(file.read_attribute_int64("/values", "hvi_checksum")),
            hvi::io::rows_checksum(std::span<const double>(whole), 3, 0));
}

TEST(H5FileChecksum, RowsDependOnTheirIndexAndEveryBit) {
  const std::vector<double> a = {1.0, 2.0, 3.0, 4.0};
  std::vector<double> swapped = {3.0, 4.0, 1.0, 2.0};  // the same rows in another order
  std::vector<double> flipped = a;
  flipped[2] = std::nextafter(flipped[2], 10.0);  // the last bit of one value
  const auto sum = [](const std::vector<double>& v) { return hvi::io::rows_checksum(std::span<const double>(v), 2, 0); };
  EXPECT_NE(sum(a), sum(swapped));
  EXPECT_NE(sum(a), sum(flipped));
  // Shares add up to the whole, in any order.
  EXPECT_EQ(hvi::io::rows_checksum(std::span<const double>(a).first(2), 2, 0) +
                hvi::io::rows_checksum(std::span<const double>(a).last(2), 2, 1),
            sum(a));
}

TEST(H5FileChecksum, ADamagedDatasetIsRefusedOnEveryRank) {
  const std::string path = scratch() + "/damaged.h5";
  const int rank = hvi::test::comm_rank();
  {
    H5File file = H5File::create(path, MPI_COMM_WORLD);
    file.write_rows<double>("/values", rows_from<double>(first_row(rank), rows_on(rank), 3), 3);
    file.close();
  }
  damage_first(path, bytes_of(rows_from<double>(1, 1, 3)));
  const H5File file = H5File::open_read(path, MPI_COMM_WORLD);
  const std::int64_t total = total_rows();
  const std::string expected = path + ": dataset '/values' does not match its checksum";
  // Every rank reading everything, and the ranks' shares in rank order (as a restart reads).
  for (const bool whole : {true, false}) {
    SCOPED_TRACE(whole ? "whole" : "shares");
    const int ranks = hvi::test::comm_size();
    const std::int64_t first = whole ? 0 : total * rank / ranks;
    const std::int64_t count = whole ? total : total * (rank + 1) / ranks - first;
    try {
      file.read_rows<double>("/values", first, count);
      ADD_FAILURE() << "the damaged dataset was read";
    } catch (const InputError& error) {
      EXPECT_EQ(error.message().rfind(expected, 0), 0u) << error.message();
    }
  }
}

TEST(H5FileChecksum, ADamagedCheckpointAttributeIsRefused) {
  const std::string path = scratch() + "/checkpoint.h5";
  hvi::FieldTable table;
  table.add_column("id", hvi::FieldType::U64, 1, hvi::kPersistent);
  table.resize(2);
  hvi::io::CheckpointMeta meta;
  meta.time = 1.2345678901234567e-3;
  meta.step = 17;
  meta.sources = {{"deck.toml", "[run]\nend_time = 1.0\n"}};
  hvi::io::write_checkpoint(path, MPI_COMM_WORLD, table, 2, meta);
  EXPECT_EQ(hvi::io::read_checkpoint_meta(path, MPI_COMM_WORLD).time, meta.time);
  damage_first(path, bytes_of(std::vector<double>{meta.time}));
  try {
    hvi::io::read_checkpoint_meta(path, MPI_COMM_WORLD);
    ADD_FAILURE() << "the damaged time was read";
  } catch (const InputError& error) {
    EXPECT_NE(error.message().find("do not match their checksum"), std::string::npos) << error.message();
  }
}

}  // namespace
