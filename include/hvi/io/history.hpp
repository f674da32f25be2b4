#pragma once
// history.csv (docs/output.md): a header row, then one row per history interval, written by rank 0 and
// flushed after every row so a crashed or interrupted run keeps what it computed.
#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace hvi::io {

class HistoryWriter {
 public:
  // Rank 0 opens `path`. With `resume_before_step` >= 0 the rows of an earlier run with a step below
  // it are kept (a restart continues the file), otherwise the file starts anew.
  HistoryWriter(const std::string& path, const std::vector<std::string>& columns, bool root,
                std::int64_t resume_before_step);
  void append(const std::vector<double>& values);

 private:
  std::ofstream out_;
  bool root_;
  std::size_t columns_;
};

}  // namespace hvi::io
