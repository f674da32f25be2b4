#pragma once
// Messages for the user: only rank 0 prints, to stdout and (once the output folder exists) to
// OUT/run.log, so run.log is exactly what rank 0 printed (docs/output.md).
#include <mpi.h>

#include <fstream>
#include <string>

namespace hvi {

class Log {
 public:
  static Log& instance();

  void set_comm(MPI_Comm comm);
  // Starts copying everything printed from now on into `path` (appending when `append`).
  void open_file(const std::string& path, bool append);
  void close_file();

  void info(const std::string& line);   // stdout
  void error(const std::string& line);  // stderr
  // From whichever rank calls it, without the others (a failure on one rank alone, just before
  // it stops the job): stderr, and appended to run.log once that exists.
  void error_from_this_rank(const std::string& line);
  bool is_root() const { return rank_ == 0; }

 private:
  Log() = default;
  void copy_to_file(const std::string& line);
  int rank_ = 0;
  std::ofstream file_;
  std::string path_;  // run.log, known on every rank
};

inline void log_info(const std::string& line) { Log::instance().info(line); }
inline void log_error(const std::string& line) { Log::instance().error(line); }

}  // namespace hvi
