// The HDF5 field-output reader of `hvi fragments` (analysis/point_cloud_h5.cpp) on any bytes, on one
// rank (MPI_COMM_SELF): the input goes to a file, as the reader reads files. libhdf5 parses the
// file's structure; hvi checks the datasets' names, shapes and types and every row checksum, and
// must end in a point cloud or hvi::InputError.
#include <hdf5.h>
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
  static const std::string path = "fuzz_points_" + std::to_string(getpid()) + ".h5";
  std::ofstream(path, std::ios::binary | std::ios::trunc).write(reinterpret_cast<const char*>(data),
                                                                static_cast<std::streamsize>(size));
  try {
    hvi::analysis::detail::read_hvi_output(path, MPI_COMM_SELF, nullptr);
  } catch (const hvi::InputError&) {
  }
  // Every file and object the reader opened is closed again, also after an error: a leaked file
  // stays open until the process ends, and HDF5 then reports "infinite loop closing library".
  if (H5Fget_obj_count(H5F_OBJ_ALL, H5F_OBJ_ALL) != 0) __builtin_trap();
  return 0;
}
