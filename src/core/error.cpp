#include "hvi/core/error.hpp"

#include <cerrno>
#include <cstring>

namespace hvi {

namespace {
std::string format_input_error(const SourceLocation& where, const std::string& key,
                               const std::string& message) {
  std::string text;
  if (!where.file.empty()) {
    text.append(where.file);
    if (where.line > 0) text.append(":").append(std::to_string(where.line));
    if (where.column > 0) text.append(":").append(std::to_string(where.column));
    text.append(": ");
  }
  text.append("error: ");
  if (!key.empty()) text.append("'").append(key).append("': ");
  text.append(message);
  return text;
}
}  // namespace

InputError::InputError(SourceLocation where, std::string key, std::string message)
    : std::runtime_error(format_input_error(where, key, message)),
      where_(std::move(where)),
      key_(std::move(key)),
      message_(std::move(message)) {}

void agree_on_root_write_failure(const std::string& failure, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  int length = rank == 0 ? static_cast<int>(failure.size()) : 0;
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length == 0) return;
  std::string message = rank == 0 ? failure : std::string(static_cast<std::size_t>(length), ' ');
  MPI_Bcast(message.data(), length, MPI_CHAR, 0, comm);
  throw WriteError(message);
}

std::string errno_cause() { return errno != 0 ? std::string(" (") + std::strerror(errno) + ")" : std::string(); }

}  // namespace hvi
