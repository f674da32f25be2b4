#pragma once
// history.csv (docs/output.md): a header row, then one row per history interval, written by rank 0 and
// flushed after every row so a crashed or interrupted run keeps what it computed. A row that cannot
// be written (no space left) throws WriteError on every rank: no row is lost in silence.
#include <mpi.h>

#include <cstdint>
#include <fstream>
#include <string>
#include <vector>

namespace hvi::io {

class HistoryWriter {
 public:
  // Rank 0 of `comm` opens `path`. With `resume_before_step` >= 0 the rows of an earlier run with a
  // step below it are kept (a restart continues the file), otherwise the file starts anew.
  // Collective, as is append().
  HistoryWriter(const std::string& path, const std::vector<std::string>& columns, MPI_Comm comm,
                std::int64_t resume_before_step);
  void append(const std::vector<double>& values);

 private:
  // Collective: WriteError on every rank when rank 0's stream has failed.
  void require_written();

  std::string path_;
  MPI_Comm comm_;
  std::ofstream out_;
  bool root_ = false;
  std::size_t columns_;
};

}  // namespace hvi::io
