#pragma once
// Errors that cross layers. Exit codes (docs/design.md): 0 ok, 1 other, 2 bad input, 3 numerical
// failure, 4 stopped by a signal, 5 an output file could not be written.
#include <mpi.h>

#include <stdexcept>
#include <string>

namespace hvi {

// kExitStopped: SIGTERM or SIGINT stopped a run after it wrote a checkpoint to resume from.
// kExitWriteFailed: an output file could not be written (disk full, folder not writable).
enum ExitCode : int {
  kExitOk = 0,
  kExitOther = 1,
  kExitBadInput = 2,
  kExitNumerical = 3,
  kExitStopped = 4,
  kExitWriteFailed = 5
};

// Where in an input file something was found. line/column are 1-based; 0 means unknown.
struct SourceLocation {
  std::string file;
  int line = 0;
  int column = 0;
};

// Bad input: a deck, mesh, option or file. what() is the complete, user-facing message
// "file:line:col: error: <key>: <message>" (parts that are unknown are left out).
class InputError : public std::runtime_error {
 public:
  InputError(SourceLocation where, std::string key, std::string message);
  explicit InputError(std::string message) : InputError({}, {}, std::move(message)) {}
  const SourceLocation& where() const { return where_; }
  const std::string& key() const { return key_; }
  const std::string& message() const { return message_; }

 private:
  SourceLocation where_;
  std::string key_;
  std::string message_;
};

// A numerical failure the run cannot recover from (NaN, inverted volume, dt below dt_min).
class NumericalError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// An output file that could not be written (no space left, a folder that is not writable); the
// message names the file and the cause. Thrown on every rank alike, so the run ends cleanly.
class WriteError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

// Collective, for a file only rank 0 writes: throws WriteError on every rank when rank 0's
// `failure` (the message) is not empty. The other ranks' argument is ignored.
void agree_on_root_write_failure(const std::string& failure, MPI_Comm comm);

// Collective: runs `write` on rank 0 alone; a WriteError it throws is thrown on every rank.
template <class Write>
void write_on_root(MPI_Comm comm, Write&& write) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string failure;
  if (rank == 0) {
    try {
      write();
    } catch (const WriteError& error) {
      failure = error.what();
    }
  }
  agree_on_root_write_failure(failure, comm);
}

// " (No space left on device)": errno's text, for a write that just failed.
std::string errno_cause();

}  // namespace hvi
