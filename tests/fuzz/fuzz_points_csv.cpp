// The CSV point-cloud reader of `hvi fragments` on any text, on one rank (MPI_COMM_SELF): the input
// goes to a file, as the reader reads files.
#include <mpi.h>
#include <unistd.h>

#include <cstddef>
#include <cstdint>
#include <fstream>
#include <string>

#include "hvi/core/error.hpp"
#include "point_cloud_input.hpp"

extern "C" int LLVMFuzzerInitialize(int* argc, char*** argv) {
  MPI_Init(argc, argv);
  return 0;
}

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::string path = "fuzz_points_" + std::to_string(getpid()) + ".csv";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  try {
    hvi::analysis::detail::read_csv_points(path, MPI_COMM_SELF);
  } catch (const hvi::InputError&) {
  }
  return 0;
}
