#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "hvi/core/error.hpp"
#include "hvi/io/h5file.hpp"
#include "point_cloud_input.hpp"

namespace hvi::analysis::detail {

namespace {

const std::string kPosition = "/particles/position", kMass = "/particles/mass", kId = "/particles/id",
                  kVelocity = "/particles/velocity", kFailed = "/particles/failed",
                  kSmoothingLength = "/particles/smoothing_length", kBody = "/particles/body";

void check_shape(const io::H5File& file, const std::string& dataset, std::int64_t rows, int components) {
  if (file.rows(dataset) != rows || file.components(dataset) != components)
    throw InputError({file.path(), 0, 0}, "", "dataset '" + dataset + "' should have " + std::to_string(rows) + " rows of " +
                     std::to_string(components) + (components == 1 ? " value" : " values") + " (docs/output.md)");
}

// Rows are read in chunks straight into the table's column: a whole-block read would first fill a
// vector of its own (twice the memory, and fresh pages cost as much as the copy).
constexpr std::int64_t kChunkRows = std::int64_t{1} << 18;

// Reads rows [first, first + count) of `dataset` into column `column`; `ok` checks every value and
// a failure throws on every rank, naming the first bad row. Collective: every rank makes as many
// reads as the rank with the most rows.
template <class T, class Ok>
void read_column(const io::H5File& file, const std::string& dataset, std::int64_t first, std::int64_t count,
                 std::int64_t chunks, FieldTable& table, int column, const char* requirement, Ok ok, MPI_Comm comm) {
  const int components = table.info(column).components;
  T* out = table.get<T>(column).data();
  long long bad = std::numeric_limits<long long>::max();
  for (std::int64_t c = 0; c < chunks; ++c) {
    const std::int64_t begin = std::min(count, c * kChunkRows), end = std::min(count, begin + kChunkRows);
    const std::vector<T> values = file.read_rows<T>(dataset, first + begin, end - begin);
    std::copy(values.begin(), values.end(), out + begin * components);
    if (bad == std::numeric_limits<long long>::max())
      for (std::size_t i = 0; i < values.size(); ++i)
        if (!ok(values[i])) {
          bad = first + begin + static_cast<long long>(i) / components;
          break;
        }
  }
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG_LONG, MPI_MIN, comm);
  if (bad != std::numeric_limits<long long>::max())
    throw InputError({file.path(), 0, 0}, "", "dataset '" + dataset + "', row " + std::to_string(bad) +
                                                  ": values must be " + requirement);
}

}  // namespace

PointCloud read_hvi_output(const std::string& path, MPI_Comm comm, const std::vector<int>* bodies) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const io::H5File file = io::H5File::open_read(path, comm);
  if (!file.exists(kPosition))
    throw InputError({path, 0, 0}, "", "no dataset '" + kPosition + "' (the file holds no particles)");
  PointCloud cloud;
  cloud.total = file.rows(kPosition);
  check_shape(file, kPosition, cloud.total, 3);
  if (!file.exists(kMass)) throw InputError({path, 0, 0}, "", "no dataset '" + kMass + "'");
  check_shape(file, kMass, cloud.total, 1);
  const bool has_id = file.exists(kId), has_velocity = file.exists(kVelocity), has_failed = file.exists(kFailed);
  if (has_id) check_shape(file, kId, cloud.total, 1);
  if (has_velocity) check_shape(file, kVelocity, cloud.total, 3);
  if (has_failed) check_shape(file, kFailed, cloud.total, 1);
  if (bodies) {
    if (!file.exists(kBody)) throw InputError({path, 0, 0}, "--bodies", "no dataset '" + kBody + "' to select bodies by");
    check_shape(file, kBody, cloud.total, 1);
  }

  // A block of rows per rank.
  const std::int64_t first = cloud.total * rank / size, count = cloud.total * (rank + 1) / size - first;
  std::int64_t chunks = (count + kChunkRows - 1) / kChunkRows;
  MPI_Allreduce(MPI_IN_PLACE, &chunks, 1, MPI_INT64_T, MPI_MAX, comm);
  cloud.n_owned = static_cast<std::size_t>(count);
  FieldTable& t = cloud.table;
  cloud.id = t.add_column("id", FieldType::U64, 1, kPersistent);
  cloud.position = t.add_column("position", FieldType::F64, 3, kPersistent);
  cloud.mass = t.add_column("mass", FieldType::F64, 1, kPersistent);
  if (has_velocity) cloud.velocity = t.add_column("velocity", FieldType::F64, 3, kPersistent);
  if (has_failed) cloud.failed = t.add_column("failed", FieldType::U8, 1, kPersistent);
  if (bodies) cloud.excluded = t.add_column("excluded", FieldType::U8, 1, kPersistent);
  t.resize(cloud.n_owned);

  auto finite = [](double v) { return std::isfinite(v); };
  auto anything = [](auto) { return true; };
  read_column<double>(file, kPosition, first, count, chunks, t, cloud.position, "finite", finite, comm);
  read_column<double>(file, kMass, first, count, chunks, t, cloud.mass, "positive and finite",
                      [](double v) { return v > 0.0 && std::isfinite(v); }, comm);
  if (has_id) {
    read_column<std::uint64_t>(file, kId, first, count, chunks, t, cloud.id, "", anything, comm);
  } else {
    auto id = t.get<std::uint64_t>(cloud.id);
    for (std::size_t i = 0; i < id.size(); ++i) id[i] = static_cast<std::uint64_t>(first) + i;
  }
  if (has_velocity) read_column<double>(file, kVelocity, first, count, chunks, t, cloud.velocity, "finite", finite, comm);
  if (has_failed) read_column<std::uint8_t>(file, kFailed, first, count, chunks, t, cloud.failed, "", anything, comm);
  if (bodies) {
    const std::vector<std::int32_t> body = file.read_rows<std::int32_t>(kBody, first, count);
    auto excluded = t.get<std::uint8_t>(cloud.excluded);
    for (std::size_t i = 0; i < body.size(); ++i)
      excluded[i] = std::find(bodies->begin(), bodies->end(), body[i]) == bodies->end();
  }
  if (file.exists(kSmoothingLength)) {
    check_shape(file, kSmoothingLength, cloud.total, 1);
    std::vector<double> h = file.read_rows<double>(kSmoothingLength, first, count);
    if (bodies) {
      const auto excluded = t.get<std::uint8_t>(cloud.excluded);
      for (std::size_t i = 0; i < h.size(); ++i)
        if (excluded[i]) h[i] = 0.0;  // not positive: left out of the median
    }
    cloud.median_smoothing_length = global_median_of_positive(h, comm);
  }
  return cloud;
}

}  // namespace hvi::analysis::detail
