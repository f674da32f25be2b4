#include "hvi/core/log.hpp"

#include <iostream>

#include "hvi/core/error.hpp"

namespace hvi {

Log& Log::instance() {
  static Log log;
  return log;
}

void Log::set_comm(MPI_Comm comm) { MPI_Comm_rank(comm, &rank_); }

void Log::open_file(const std::string& path, bool append) {
  path_ = path;
  if (rank_ != 0) return;
  file_.close();
  file_.open(path, append ? std::ios::app : std::ios::trunc);
}

void Log::close_file() {
  file_.close();
  path_.clear();
}

void Log::info(const std::string& line) {
  if (rank_ != 0) return;
  std::cout << line << '\n' << std::flush;
  copy_to_file(line);
}

void Log::error(const std::string& line) {
  if (rank_ != 0) return;
  std::cerr << line << '\n' << std::flush;
  copy_to_file(line);
}

// run.log is a copy of what the terminal shows: when it cannot be written (no space left), the
// run goes on and says so once, rather than lose its lines in silence.
void Log::copy_to_file(const std::string& line) {
  if (!file_.is_open()) return;
  file_ << line << '\n' << std::flush;
  if (file_) return;
  const std::string cause = errno_cause();
  file_.close();
  path_.clear();
  std::cerr << "warning: cannot write run.log" + cause + "; its lines from here on are on the terminal only\n"
            << std::flush;
}

void Log::error_from_this_rank(const std::string& line) {
  std::cerr << line + '\n' << std::flush;  // one write: other ranks' output does not split it
  if (file_.is_open()) {
    file_ << line << '\n' << std::flush;
  } else if (!path_.empty()) {
    std::ofstream(path_, std::ios::app) << line << '\n' << std::flush;
  }
}

}  // namespace hvi
