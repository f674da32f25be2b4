#pragma once
// A collective parallel HDF5 file (MPI-IO driver). Every rank calls every method, in the same order,
// with its own part of the data; rows are laid out in rank order. Errors throw hvi::InputError
// naming the file and the dataset (reading) or hvi::WriteError (writing), and a failure on any
// rank throws on every rank, so that no rank is left waiting in a collective call. HDF5's own
// error stacks are not printed. `comm` must outlive the file.
#include <mpi.h>

#include <cstdint>
#include <span>
#include <string>
#include <vector>

namespace hvi::io {

class H5File {
 public:
  // Creates (truncates) `path` for writing.
  static H5File create(const std::string& path, MPI_Comm comm);
  // Opens an existing file read-only. Throws InputError "<path>: cannot open HDF5 file" if it is
  // missing or not HDF5.
  static H5File open_read(const std::string& path, MPI_Comm comm);

  H5File(H5File&& other) noexcept;
  H5File& operator=(H5File&& other) noexcept;
  H5File(const H5File&) = delete;
  H5File& operator=(const H5File&) = delete;
  ~H5File();     // closes; a failure to flush goes unreported, so writers call close()
  void close();  // collective, idempotent; throws WriteError if the file cannot be flushed

  const std::string& path() const { return path_; }
  MPI_Comm comm() const { return comm_; }

  // Scalar attributes on a group or dataset (object "/" is the root group; groups are created as
  // needed; an attribute of the same name is replaced). Every rank passes the same value. Strings
  // are variable-length UTF-8, which h5py reads as str.
  void write_attribute(const std::string& object, const std::string& name, double value);
  void write_attribute(const std::string& object, const std::string& name, std::int64_t value);
  void write_attribute(const std::string& object, const std::string& name, int value);
  void write_attribute(const std::string& object, const std::string& name, const std::string& value);
  double read_attribute_double(const std::string& object, const std::string& name) const;
  std::int64_t read_attribute_int64(const std::string& object, const std::string& name) const;
  std::string read_attribute_string(const std::string& object, const std::string& name) const;
  bool has_attribute(const std::string& object, const std::string& name) const;

  // Writes dataset `dataset` ("/particles/position") of shape [N] (ncomp == 1) or [N, ncomp],
  // N = sum over ranks of local.size() / ncomp. Intermediate groups are created. Collective: one
  // H5Dwrite for all ranks. Every rank passes the same ncomp; the dataset must not exist yet.
  template <class T>
  void write_rows(const std::string& dataset, std::span<const T> local, int ncomp = 1);

  // Reads rows [first, first + count) of a dataset written by write_rows (count may be 0), each
  // rank its own range; HDF5 converts from the stored type (e.g. float to double). Every dataset
  // write_rows writes carries a checksum of its rows (io/row_checksum.hpp); a read in which every
  // rank reads all rows, or the ranks' ranges partition them in rank order, checks it and throws
  // InputError "does not match its checksum" on every rank for a damaged file.
  template <class T>
  std::vector<T> read_rows(const std::string& dataset, std::int64_t first, std::int64_t count) const;

  bool exists(const std::string& object) const;         // group or dataset
  std::int64_t rows(const std::string& dataset) const;  // first dimension
  int components(const std::string& dataset) const;     // second dimension, 1 for rank-1 datasets

  // A whole (small) byte string as a rank-1 uint8 dataset written by rank 0 / read by everybody.
  void write_blob(const std::string& dataset, const std::string& bytes);
  std::string read_blob(const std::string& dataset) const;

 private:
  H5File(std::string path, MPI_Comm comm, long long file_id);
  template <class T>
  void write_rows_once(const std::string& dataset, std::span<const T> local, int ncomp);
  // Runs `write`; a WriteError from it abandons the file (below) and goes on.
  template <class Write>
  void guard_write(Write&& write);
  void abandon();
  std::string path_;
  MPI_Comm comm_ = MPI_COMM_NULL;
  long long file_ = -1;  // hid_t, kept opaque so this header does not pull in hdf5.h
  bool abandoned_ = false;  // left open after a failed write: never closed
};

// Whether a write has failed (WriteError) in this process. HDF5 cannot then be shut down safely:
// its files stay open and the application ends the job with MPI_Abort instead of MPI_Finalize.
bool hdf5_write_failed();

// The first row this rank writes/reads when every rank has `local_rows` rows in rank order.
std::int64_t exclusive_row_offset(std::int64_t local_rows, MPI_Comm comm);

}  // namespace hvi::io
