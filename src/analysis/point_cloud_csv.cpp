#include <charconv>
#include <cmath>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <limits>
#include <span>
#include <string_view>
#include <vector>

#include "hvi/core/error.hpp"
#include "point_cloud_input.hpp"

namespace hvi::analysis::detail {

namespace {

constexpr std::string_view kColumns[] = {"x", "y", "z", "mass", "vx", "vy", "vz"};

std::string_view trim(std::string_view s) {
  const auto first = s.find_first_not_of(" \t\r");
  if (first == std::string_view::npos) return {};
  return s.substr(first, s.find_last_not_of(" \t\r") - first + 1);
}

// 4 (x,y,z,mass) or 7 (with vx,vy,vz) columns; 0 for any other header.
int header_columns(std::string_view header) {
  int n = 0;
  while (true) {
    const std::size_t comma = header.find(',');
    if (n == 7 || trim(header.substr(0, comma)) != kColumns[n]) return 0;
    ++n;
    if (comma == std::string_view::npos) break;
    header.remove_prefix(comma + 1);
  }
  return n == 4 || n == 7 ? n : 0;
}

struct LineError {
  long long line = -1;  // index among this rank's lines, -1: none
  std::string key, message;
};

// Parses one data line into `values`; a message (and the column it concerns) when it is bad.
bool parse_line(std::string_view line, int columns, double* values, LineError& error) {
  int n = 0;
  while (true) {
    const std::size_t comma = line.find(',');
    if (n < columns) {
      const std::string_view field = trim(line.substr(0, comma));
      // from_chars takes no leading '+', which some writers put before positive numbers.
      const std::string_view number = field.starts_with('+') ? field.substr(1) : field;
      const auto [end, ec] = std::from_chars(number.data(), number.data() + number.size(), values[n]);
      if (number.empty() || ec != std::errc() || end != number.data() + number.size()) {
        error.key = kColumns[n];
        error.message = "expected a number, got '" + std::string(field) + "'";
        return false;
      }
      const bool mass = n == 3;
      if (!std::isfinite(values[n]) || (mass && !(values[n] > 0.0))) {
        error.key = kColumns[n];
        error.message = std::string(mass ? "must be positive and finite" : "must be finite") + ", got '" +
                        std::string(field) + "'";
        return false;
      }
    }
    ++n;
    if (comma == std::string_view::npos) break;
    line.remove_prefix(comma + 1);
  }
  if (n != columns) {
    error.message = "expected " + std::to_string(columns) + " values (as in the header), got " + std::to_string(n);
    return false;
  }
  return true;
}

// This rank's bytes: the lines that start in its share of the data, read whole.
std::string read_share(std::ifstream& in, std::uintmax_t data_start, std::uintmax_t file_size, int rank, int size,
                       std::uintmax_t& share_end) {
  const std::uintmax_t length = file_size - data_start;
  const std::uintmax_t begin = data_start + length * rank / size, end = data_start + length * (rank + 1) / size;
  // One byte before the share tells whether a line starts right at `begin`.
  const std::uintmax_t from = begin > data_start ? begin - 1 : begin;
  std::string bytes(end - from, '\0');
  in.seekg(static_cast<std::streamoff>(from));
  in.read(bytes.data(), static_cast<std::streamsize>(bytes.size()));
  // The last line that starts in the share may run past its end.
  char c;
  while (!bytes.empty() && bytes.back() != '\n' && in.get(c)) bytes.push_back(c);
  std::size_t skip = 0;
  if (begin > data_start) {
    const std::size_t newline = bytes.find('\n');
    skip = newline == std::string::npos ? bytes.size() : newline + 1;
  }
  share_end = end - from;  // lines starting at or after this offset belong to the next rank
  if (skip > share_end) skip = share_end;
  share_end -= skip;
  return bytes.substr(skip);
}

}  // namespace

PointCloud read_csv_points(const std::string& path, MPI_Comm comm) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  std::ifstream in(path, std::ios::binary);
  std::error_code ec;
  const std::uintmax_t file_size = std::filesystem::file_size(path, ec);
  int readable = in && !ec ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &readable, 1, MPI_INT, MPI_MIN, comm);
  if (!readable) throw InputError({path, 0, 0}, "", "cannot open file");

  std::string header;
  std::getline(in, header);
  const int columns = header_columns(header);
  if (columns == 0)
    throw InputError({path, 1, 0}, "",
                     "expected the header x,y,z,mass or x,y,z,mass,vx,vy,vz, got '" + std::string(trim(header)) + "'");
  const std::uintmax_t data_start = std::min<std::uintmax_t>(header.size() + 1, file_size);

  std::uintmax_t share_end = 0;
  const std::string bytes = read_share(in, data_start, file_size, rank, size, share_end);
  std::vector<double> values;
  LineError error;
  long long lines = 0;
  {
    double row[7];
    std::size_t at = 0;
    while (at < share_end) {
      const std::size_t newline = bytes.find('\n', at);
      const std::size_t stop = newline == std::string::npos ? bytes.size() : newline;
      const std::string_view line(bytes.data() + at, stop - at);
      if (error.line < 0 && !trim(line).empty()) {
        if (parse_line(line, columns, row, error))
          values.insert(values.end(), row, row + columns);
        else
          error.line = lines;
      }
      ++lines;
      at = stop + 1;
    }
  }

  // Line numbers (the header is line 1) and the first bad line over all ranks.
  long long first_line = 0;
  MPI_Exscan(&lines, &first_line, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) first_line = 0;
  long long bad = error.line < 0 ? std::numeric_limits<long long>::max() : 2 + first_line + error.line;
  MPI_Allreduce(MPI_IN_PLACE, &bad, 1, MPI_LONG_LONG, MPI_MIN, comm);
  if (bad != std::numeric_limits<long long>::max()) {
    int root = error.line >= 0 && 2 + first_line + error.line == bad ? rank : size;
    MPI_Allreduce(MPI_IN_PLACE, &root, 1, MPI_INT, MPI_MIN, comm);
    std::string text = error.key + '\n' + error.message;
    int length = static_cast<int>(text.size());
    MPI_Bcast(&length, 1, MPI_INT, root, comm);
    text.resize(length);
    MPI_Bcast(text.data(), length, MPI_CHAR, root, comm);
    const std::size_t split = text.find('\n');
    throw InputError({path, static_cast<int>(std::min<long long>(bad, std::numeric_limits<int>::max())), 0},
                     text.substr(0, split), text.substr(split + 1));
  }

  PointCloud cloud;
  cloud.n_owned = values.size() / columns;
  long long points = static_cast<long long>(cloud.n_owned), first_id = 0;
  MPI_Exscan(&points, &first_id, 1, MPI_LONG_LONG, MPI_SUM, comm);
  if (rank == 0) first_id = 0;
  MPI_Allreduce(&points, &cloud.total, 1, MPI_INT64_T, MPI_SUM, comm);
  FieldTable& t = cloud.table;
  cloud.id = t.add_column("id", FieldType::U64, 1, kPersistent);
  cloud.position = t.add_column("position", FieldType::F64, 3, kPersistent);
  cloud.mass = t.add_column("mass", FieldType::F64, 1, kPersistent);
  if (columns == 7) cloud.velocity = t.add_column("velocity", FieldType::F64, 3, kPersistent);
  t.resize(cloud.n_owned);
  auto id = t.get<std::uint64_t>(cloud.id);
  auto x = t.get<double>(cloud.position);
  auto m = t.get<double>(cloud.mass);
  const std::span<double> v = columns == 7 ? t.get<double>(cloud.velocity) : std::span<double>();
  for (std::size_t i = 0; i < cloud.n_owned; ++i) {
    const double* row = &values[i * columns];
    id[i] = static_cast<std::uint64_t>(first_id) + i;
    for (int k = 0; k < 3; ++k) x[3 * i + k] = row[k];
    m[i] = row[3];
    if (!v.empty())
      for (int k = 0; k < 3; ++k) v[3 * i + k] = row[4 + k];
  }
  return cloud;
}

}  // namespace hvi::analysis::detail
