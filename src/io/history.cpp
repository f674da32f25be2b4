#include "hvi/io/history.hpp"

#include <cerrno>
#include <cstdio>
#include <filesystem>
#include <sstream>
#include <stdexcept>

#include "hvi/core/error.hpp"

namespace hvi::io {

namespace {

std::string join(const std::vector<std::string>& columns) {
  std::string line;
  for (std::size_t i = 0; i < columns.size(); ++i) line += (i ? "," : "") + columns[i];
  return line;
}

// Rows of an existing history whose step (second column) is below `step`, header excluded.
std::vector<std::string> rows_before(const std::string& path, std::int64_t step) {
  std::vector<std::string> rows;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // header
  while (std::getline(in, line)) {
    const std::size_t comma = line.find(',');
    if (comma == std::string::npos) continue;
    try {
      if (std::stoll(line.substr(comma + 1)) < step) rows.push_back(line);
    } catch (const std::exception&) {
      // a truncated last row of an interrupted run: dropped
    }
  }
  return rows;
}

}  // namespace

HistoryWriter::HistoryWriter(const std::string& path, const std::vector<std::string>& columns, MPI_Comm comm,
                             std::int64_t resume_before_step)
    : path_(path), comm_(comm), columns_(columns.size()) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  root_ = rank == 0;
  if (root_) {
    std::vector<std::string> kept;
    if (resume_before_step >= 0 && std::filesystem::exists(path)) kept = rows_before(path, resume_before_step);
    out_.open(path, std::ios::trunc);
    out_ << join(columns) << '\n';
    for (const std::string& row : kept) out_ << row << '\n';
    out_.flush();
  }
  require_written();
}

void HistoryWriter::require_written() {
  agree_on_root_write_failure(root_ && !out_ ? "cannot write " + path_ + errno_cause() : std::string(), comm_);
}

void HistoryWriter::append(const std::vector<double>& values) {
  if (!root_) {
    require_written();
    return;
  }
  char number[32];
  for (std::size_t i = 0; i < values.size(); ++i) {
    // step (column 1) as an integer, everything else with full precision
    if (i == 1)
      std::snprintf(number, sizeof number, "%lld", static_cast<long long>(values[i]));
    else
      std::snprintf(number, sizeof number, "%.10e", values[i]);
    out_ << (i ? "," : "") << number;
  }
  out_ << '\n';
  out_.flush();
  require_written();
}

}  // namespace hvi::io
