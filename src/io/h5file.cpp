#include "hvi/io/h5file.hpp"

#include <hdf5.h>

#include <algorithm>
#include <array>
#include <filesystem>
#include <initializer_list>
#include <stdexcept>
#include <type_traits>
#include <utility>

#include "hvi/core/error.hpp"
#include "hvi/io/row_checksum.hpp"

namespace hvi::io {

namespace {

// Owns one HDF5 identifier and releases it with the matching H5?close, so that every early
// return and throw below leaves no object open (an open object keeps H5Fclose from finishing).
class Handle {
 public:
  using Closer = herr_t (*)(hid_t);
  Handle(hid_t id, Closer closer) : id_(id), closer_(closer) {}
  Handle(Handle&& other) noexcept : id_(std::exchange(other.id_, H5I_INVALID_HID)), closer_(other.closer_) {}
  Handle& operator=(Handle&& other) noexcept {
    if (this != &other) {
      reset();
      id_ = std::exchange(other.id_, H5I_INVALID_HID);
      closer_ = other.closer_;
    }
    return *this;
  }
  Handle(const Handle&) = delete;
  Handle& operator=(const Handle&) = delete;
  ~Handle() { reset(); }

  hid_t get() const { return id_; }
  bool valid() const { return id_ >= 0; }

 private:
  void reset() {
    if (id_ >= 0) closer_(id_);
    id_ = H5I_INVALID_HID;
  }
  hid_t id_;
  Closer closer_;
};

// Silences HDF5's automatic error-stack printing while alive. Every call below checks its own
// status and throws one message naming the file and dataset; the default handler would print a
// page-long stack on every rank first, even for a question like "does this dataset exist?".
class QuietErrors {
 public:
  QuietErrors() {
    H5Eget_auto2(H5E_DEFAULT, &handler_, &data_);
    H5Eset_auto2(H5E_DEFAULT, nullptr, nullptr);
  }
  QuietErrors(const QuietErrors&) = delete;
  QuietErrors& operator=(const QuietErrors&) = delete;
  ~QuietErrors() { H5Eset_auto2(H5E_DEFAULT, handler_, data_); }

 private:
  H5E_auto2_t handler_ = nullptr;
  void* data_ = nullptr;
};

// The innermost description on HDF5's error stack (the root cause, e.g. "No space left on
// device"), as " (...)" for appending to a message. Must run right after the failing call:
// the next HDF5 API call clears the stack.
std::string hdf5_cause() {
  std::string cause;
  H5Ewalk2(
      H5E_DEFAULT, H5E_WALK_DOWNWARD,
      [](unsigned, const H5E_error2_t* entry, void* out) -> herr_t {
        if (entry->desc != nullptr && entry->desc[0] != '\0') *static_cast<std::string*>(out) = entry->desc;
        return 0;
      },
      &cause);
  return cause.empty() ? std::string() : " (" + cause + ")";
}

// True on every rank when `ok` is true on every rank. Collective HDF5 calls hang if some ranks
// skip them, so a failure on any rank has to become a throw on all ranks.
bool all_ranks(bool ok, MPI_Comm comm) {
  int value = ok ? 1 : 0;
  MPI_Allreduce(MPI_IN_PLACE, &value, 1, MPI_INT, MPI_LAND, comm);
  return value != 0;
}

// The outcome of a sequence of HDF5 calls on this rank. `failed()` has to be built right after
// the failing call, before a Handle closes something and thereby clears the error stack.
struct Status {
  bool ok = true;
  std::string cause;
};

Status failed() { return {false, hdf5_cause()}; }

// Files left open after a failed write (H5File::abandon).
int abandoned_files = 0;

// Throws Error on every rank unless the step succeeded on every rank. `what` describes the step;
// the rank that failed appends HDF5's cause, the others say that somebody else failed.
template <class Error>
void require_on_all_ranks(const Status& status, MPI_Comm comm, const std::string& what) {
  if (all_ranks(status.ok, comm)) return;
  throw Error(what + (status.ok ? " (failed on another rank)" : status.cause));
}

// For a single call whose result was just checked: the error stack still holds its cause.
template <class Error>
void require_on_all_ranks(bool ok, MPI_Comm comm, const std::string& what) {
  require_on_all_ranks<Error>(ok ? Status{} : failed(), comm, what);
}

template <class T>
hid_t native_type() {
  if constexpr (std::is_same_v<T, double>) return H5T_NATIVE_DOUBLE;
  else if constexpr (std::is_same_v<T, float>) return H5T_NATIVE_FLOAT;
  else if constexpr (std::is_same_v<T, std::int64_t>) return H5T_NATIVE_INT64;
  else if constexpr (std::is_same_v<T, std::uint64_t>) return H5T_NATIVE_UINT64;
  else if constexpr (std::is_same_v<T, std::int32_t>) return H5T_NATIVE_INT32;
  else if constexpr (std::is_same_v<T, std::uint8_t>) return H5T_NATIVE_UINT8;
  else static_assert(!sizeof(T), "no HDF5 type for this element type");
}

Handle mpio_file_access(MPI_Comm comm) {
  Handle fapl(H5Pcreate(H5P_FILE_ACCESS), H5Pclose);
  H5Pset_fapl_mpio(fapl.get(), comm, MPI_INFO_NULL);
  // Metadata is flushed by all ranks together in a few large writes instead of rank 0 alone in
  // many small ones; every call here is collective anyway.
  H5Pset_coll_metadata_write(fapl.get(), true);
  return fapl;
}

Handle collective_transfer() {
  Handle dxpl(H5Pcreate(H5P_DATASET_XFER), H5Pclose);
  H5Pset_dxpl_mpio(dxpl.get(), H5FD_MPIO_COLLECTIVE);
  return dxpl;
}

// Link creation that makes missing parent groups ("/particles" for "/particles/id").
Handle with_parent_groups() {
  Handle lcpl(H5Pcreate(H5P_LINK_CREATE), H5Pclose);
  H5Pset_create_intermediate_group(lcpl.get(), 1);
  return lcpl;
}

// Whether `object` names a group or dataset. H5Oexists_by_name alone fails (instead of
// answering false) when a parent is missing, so walk the path one link at a time.
bool object_exists(hid_t file, const std::string& object) {
  if (object.empty()) return false;
  std::string prefix;
  std::size_t begin = 0;
  while (begin < object.size()) {
    std::size_t end = object.find('/', begin);
    if (end == std::string::npos) end = object.size();
    if (end > begin) {
      prefix += '/';
      prefix.append(object, begin, end - begin);
      if (H5Lexists(file, prefix.c_str(), H5P_DEFAULT) <= 0) return false;
    }
    begin = end + 1;
  }
  // The last link may be a dangling soft link; only an object behind it counts.
  return H5Oexists_by_name(file, prefix.empty() ? "/" : prefix.c_str(), H5P_DEFAULT) > 0;
}

std::string quoted(const std::string& name) { return "'" + name + "'"; }

// The attribute that holds a dataset's row checksum (io/row_checksum.hpp).
constexpr const char* kChecksumAttribute = "hvi_checksum";

// Using a closed (or moved-from) file is a programming error, not bad input; without this check
// it would surface as a misleading "no dataset".
void require_open(long long file, const std::string& path) {
  if (file < 0) throw std::logic_error(path + ": HDF5 file is not open");
}

struct Shape {
  std::int64_t rows = 0;
  int components = 1;
};

}  // namespace

std::int64_t exclusive_row_offset(std::int64_t local_rows, MPI_Comm comm) {
  std::int64_t offset = 0;
  MPI_Exscan(&local_rows, &offset, 1, MPI_INT64_T, MPI_SUM, comm);
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  return rank == 0 ? 0 : offset;  // MPI leaves rank 0's result undefined
}

H5File::H5File(std::string path, MPI_Comm comm, long long file_id)
    : path_(std::move(path)), comm_(comm), file_(file_id) {}

H5File H5File::create(const std::string& path, MPI_Comm comm) {
  const QuietErrors quiet;
  const Handle fapl = mpio_file_access(comm);
  const hid_t file = H5Fcreate(path.c_str(), H5F_ACC_TRUNC, H5P_DEFAULT, fapl.get());
  const bool ok = file >= 0;
  const std::string cause = ok ? std::string() : hdf5_cause();
  if (!all_ranks(ok, comm)) {
    // Where it was created it stays open: closing is collective, and some ranks have no file.
    if (ok) ++abandoned_files;
    throw WriteError(path + ": cannot create HDF5 file" + (ok ? " (failed on another rank)" : cause));
  }
  return H5File(path, comm, file);
}

H5File H5File::open_read(const std::string& path, MPI_Comm comm) {
  const QuietErrors quiet;
  // Checked before H5Fopen, which would fail with a stack of HDF5 internals instead of the
  // one line a user needs; every rank checks because a shared file system may disagree.
  std::error_code ignored;
  const bool readable = std::filesystem::is_regular_file(path, ignored) && H5Fis_hdf5(path.c_str()) > 0;
  hid_t file = H5I_INVALID_HID;
  if (all_ranks(readable, comm)) {
    const Handle fapl = mpio_file_access(comm);
    file = H5Fopen(path.c_str(), H5F_ACC_RDONLY, fapl.get());
  }
  if (!all_ranks(file >= 0, comm)) {
    if (file >= 0) H5Fclose(file);
    throw InputError(path + ": cannot open HDF5 file");
  }
  return H5File(path, comm, file);
}

H5File::H5File(H5File&& other) noexcept
    : path_(std::move(other.path_)),
      comm_(std::exchange(other.comm_, MPI_COMM_NULL)),
      file_(std::exchange(other.file_, H5I_INVALID_HID)),
      abandoned_(std::exchange(other.abandoned_, false)) {}

H5File& H5File::operator=(H5File&& other) noexcept {
  if (this != &other) {
    const QuietErrors quiet;
    if (file_ >= 0 && !abandoned_) H5Fclose(file_);
    path_ = std::move(other.path_);
    comm_ = std::exchange(other.comm_, MPI_COMM_NULL);
    file_ = std::exchange(other.file_, H5I_INVALID_HID);
    abandoned_ = std::exchange(other.abandoned_, false);
  }
  return *this;
}

// A destructor must not throw, so a failure to flush shows up only through an explicit close().
H5File::~H5File() {
  const QuietErrors quiet;
  if (file_ >= 0 && !abandoned_) H5Fclose(file_);
}

bool hdf5_write_failed() { return abandoned_files > 0; }

// After a failed write HDF5's collective state is undefined: closing the file can crash, or leave
// the ranks waiting for each other inside HDF5 (seen with a full disk on 2 ranks). The file is left
// open, and the application ends the job with MPI_Abort (hdf5_write_failed()).
template <class Write>
void H5File::guard_write(Write&& write) {
  try {
    write();
  } catch (const WriteError&) {
    abandon();
    throw;
  }
}

void H5File::abandon() {
  if (abandoned_ || file_ < 0) return;
  abandoned_ = true;
  ++abandoned_files;
}

void H5File::close() {
  if (file_ < 0 || abandoned_) return;
  const QuietErrors quiet;
  const bool ok = H5Fclose(std::exchange(file_, H5I_INVALID_HID)) >= 0;
  if (!ok) ++abandoned_files;  // HDF5 may still hold it
  require_on_all_ranks<WriteError>(ok, comm_, path_ + ": cannot close HDF5 file");
}

// ---- attributes ----

namespace {

// Writes one scalar attribute, replacing an existing one of that name, and creating `object` as
// a group when nothing of that name exists yet.
Status put_attribute(hid_t file, const std::string& object, const std::string& name, hid_t type,
                     const void* value) {
  if (!object_exists(file, object)) {
    const Handle lcpl = with_parent_groups();
    const Handle group(H5Gcreate2(file, object.c_str(), lcpl.get(), H5P_DEFAULT, H5P_DEFAULT), H5Gclose);
    if (!group.valid()) return failed();
  }
  const Handle target(H5Oopen(file, object.c_str(), H5P_DEFAULT), H5Oclose);
  if (!target.valid()) return failed();
  const htri_t present = H5Aexists(target.get(), name.c_str());
  if (present < 0 || (present > 0 && H5Adelete(target.get(), name.c_str()) < 0)) return failed();
  const Handle space(H5Screate(H5S_SCALAR), H5Sclose);
  const Handle attribute(H5Acreate2(target.get(), name.c_str(), type, space.get(), H5P_DEFAULT, H5P_DEFAULT),
                         H5Aclose);
  if (!attribute.valid() || H5Awrite(attribute.get(), type, value) < 0) return failed();
  return {};
}

// Variable-length UTF-8: h5py reads it as str, and it has no length limit or padding to strip.
Handle utf8_string_type() {
  Handle type(H5Tcopy(H5T_C_S1), H5Tclose);
  H5Tset_size(type.get(), H5T_VARIABLE);
  H5Tset_cset(type.get(), H5T_CSET_UTF8);
  return type;
}

// Collective: every rank writes the same value, as HDF5 requires for metadata changes.
void write_attribute_on_all_ranks(long long file, MPI_Comm comm, const std::string& path,
                                  const std::string& object, const std::string& name, hid_t type,
                                  const void* value) {
  require_open(file, path);
  require_on_all_ranks<WriteError>(
      put_attribute(file, object, name, type, value), comm,
      path + ": cannot write attribute " + quoted(name) + " on " + quoted(object));
}

}  // namespace

void H5File::write_attribute(const std::string& object, const std::string& name, double value) {
  const QuietErrors quiet;
  guard_write([&] { write_attribute_on_all_ranks(file_, comm_, path_, object, name, H5T_NATIVE_DOUBLE, &value); });
}

void H5File::write_attribute(const std::string& object, const std::string& name, std::int64_t value) {
  const QuietErrors quiet;
  guard_write([&] { write_attribute_on_all_ranks(file_, comm_, path_, object, name, H5T_NATIVE_INT64, &value); });
}

void H5File::write_attribute(const std::string& object, const std::string& name, int value) {
  const QuietErrors quiet;
  guard_write([&] { write_attribute_on_all_ranks(file_, comm_, path_, object, name, H5T_NATIVE_INT, &value); });
}

void H5File::write_attribute(const std::string& object, const std::string& name, const std::string& value) {
  const QuietErrors quiet;
  const Handle type = utf8_string_type();
  const char* text = value.c_str();
  guard_write([&] { write_attribute_on_all_ranks(file_, comm_, path_, object, name, type.get(), &text); });
}

bool H5File::has_attribute(const std::string& object, const std::string& name) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return object_exists(file_, object) &&
         H5Aexists_by_name(file_, object.c_str(), name.c_str(), H5P_DEFAULT) > 0;
}

namespace {

// Opens attribute `name` of `object` for reading; InputError when either is missing. Every rank
// reads the same metadata, so every rank throws alike without communicating.
Handle open_attribute(hid_t file, const std::string& path, const std::string& object,
                      const std::string& name) {
  if (!object_exists(file, object) ||
      H5Aexists_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT) <= 0) {
    throw InputError(path + ": no attribute " + quoted(name) + " on " + quoted(object));
  }
  Handle attribute(H5Aopen_by_name(file, object.c_str(), name.c_str(), H5P_DEFAULT, H5P_DEFAULT), H5Aclose);
  const Handle space(H5Aget_space(attribute.get()), H5Sclose);
  if (!space.valid() || H5Sget_simple_extent_npoints(space.get()) != 1) {
    throw InputError(path + ": attribute " + quoted(name) + " on " + quoted(object) +
                     " is not a single value");
  }
  return attribute;
}

// Reads a numeric attribute as `memory_type` (HDF5 converts, e.g. int32 to int64) after checking
// that the stored type is one of `classes`, so a string never silently turns into a number.
template <class T>
T read_number(hid_t file, const std::string& path, const std::string& object, const std::string& name,
              hid_t memory_type, std::initializer_list<H5T_class_t> classes, const char* kind) {
  const Handle attribute = open_attribute(file, path, object, name);
  const Handle type(H5Aget_type(attribute.get()), H5Tclose);
  const H5T_class_t stored = H5Tget_class(type.get());
  T value{};
  if (std::find(classes.begin(), classes.end(), stored) == classes.end() ||
      H5Aread(attribute.get(), memory_type, &value) < 0) {
    throw InputError(path + ": attribute " + quoted(name) + " on " + quoted(object) + " is not " + kind);
  }
  return value;
}

}  // namespace

double H5File::read_attribute_double(const std::string& object, const std::string& name) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return read_number<double>(file_, path_, object, name, H5T_NATIVE_DOUBLE, {H5T_FLOAT, H5T_INTEGER},
                             "a number");
}

std::int64_t H5File::read_attribute_int64(const std::string& object, const std::string& name) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return read_number<std::int64_t>(file_, path_, object, name, H5T_NATIVE_INT64, {H5T_INTEGER}, "an integer");
}

std::string H5File::read_attribute_string(const std::string& object, const std::string& name) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  const Handle attribute = open_attribute(file_, path_, object, name);
  const Handle type(H5Aget_type(attribute.get()), H5Tclose);
  const std::string not_string =
      path_ + ": attribute " + quoted(name) + " on " + quoted(object) + " is not a string";
  if (H5Tget_class(type.get()) != H5T_STRING) throw InputError(not_string);
  if (H5Tis_variable_str(type.get()) > 0) {
    char* text = nullptr;
    if (H5Aread(attribute.get(), type.get(), &text) < 0) throw InputError(not_string);
    std::string value = text != nullptr ? text : "";
    H5free_memory(text);
    return value;
  }
  // Fixed-length strings (written by other tools) are padded to their size with NULs or spaces.
  std::string value(H5Tget_size(type.get()), '\0');
  if (H5Aread(attribute.get(), type.get(), value.data()) < 0) throw InputError(not_string);
  if (H5Tget_strpad(type.get()) == H5T_STR_SPACEPAD) {
    value.erase(value.find_last_not_of(' ') + 1);
  } else {
    value.erase(std::min(value.find('\0'), value.size()));
  }
  return value;
}

// ---- datasets ----

namespace {

Handle open_dataset(hid_t file, const std::string& path, const std::string& dataset) {
  // Same metadata on every rank, so every rank throws alike without communicating.
  if (!object_exists(file, dataset)) throw InputError(path + ": no dataset " + quoted(dataset));
  Handle handle(H5Dopen2(file, dataset.c_str(), H5P_DEFAULT), H5Dclose);
  if (!handle.valid()) throw InputError(path + ": " + quoted(dataset) + " is not a dataset");
  return handle;
}

Shape shape_of(hid_t dataset, const std::string& path, const std::string& name) {
  const Handle space(H5Dget_space(dataset), H5Sclose);
  const int rank = space.valid() ? H5Sget_simple_extent_ndims(space.get()) : -1;
  if (rank != 1 && rank != 2) {
    throw InputError(path + ": dataset " + quoted(name) + " is not a table of rows (rank " +
                     std::to_string(rank) + ")");
  }
  std::array<hsize_t, 2> dims{0, 1};
  H5Sget_simple_extent_dims(space.get(), dims.data(), nullptr);
  return {static_cast<std::int64_t>(dims[0]), static_cast<int>(dims[1])};
}

// Selects rows [first, first + count) of `file_space` and returns the matching memory space.
// An empty range selects nothing on both sides, which is how a rank with no rows still takes
// part in the collective transfer.
Handle select_rows(hid_t file_space, int dataset_rank, std::int64_t first, std::int64_t count, int ncomp) {
  const std::array<hsize_t, 2> start{static_cast<hsize_t>(first), 0};
  const std::array<hsize_t, 2> extent{static_cast<hsize_t>(count), static_cast<hsize_t>(ncomp)};
  Handle memory(H5Screate_simple(dataset_rank, extent.data(), nullptr), H5Sclose);
  if (count == 0) {
    H5Sselect_none(file_space);
    H5Sselect_none(memory.get());
  } else {
    H5Sselect_hyperslab(file_space, H5S_SELECT_SET, start.data(), nullptr, extent.data(), nullptr);
  }
  return memory;
}

}  // namespace

template <class T>
void H5File::write_rows(const std::string& dataset, std::span<const T> local, int ncomp) {
  guard_write([&] { write_rows_once<T>(dataset, local, ncomp); });
}

template <class T>
void H5File::write_rows_once(const std::string& dataset, std::span<const T> local, int ncomp) {
  const QuietErrors quiet;
  require_open(file_, path_);
  // Agree on the shape before the collective create: every rank must pass whole rows of the
  // same width. The reduced values are equal everywhere, so all ranks decide alike.
  std::array<long long, 3> agreement{(ncomp >= 1 && local.size() % ncomp == 0) ? 0 : 1, ncomp, -ncomp};
  MPI_Allreduce(MPI_IN_PLACE, agreement.data(), 3, MPI_LONG_LONG, MPI_MAX, comm_);
  if (agreement[0] != 0 || agreement[1] != -agreement[2]) {
    throw std::runtime_error(path_ + ": cannot write dataset " + quoted(dataset) +
                             ": ranks disagree on the number of components or pass partial rows");
  }
  const std::int64_t local_rows = static_cast<std::int64_t>(local.size()) / ncomp;
  std::int64_t global_rows = 0;
  MPI_Allreduce(&local_rows, &global_rows, 1, MPI_INT64_T, MPI_SUM, comm_);
  const std::int64_t first = exclusive_row_offset(local_rows, comm_);

  const int dataset_rank = ncomp == 1 ? 1 : 2;
  const std::array<hsize_t, 2> dims{static_cast<hsize_t>(global_rows), static_cast<hsize_t>(ncomp)};
  const Handle file_space(H5Screate_simple(dataset_rank, dims.data(), nullptr), H5Sclose);
  const Handle lcpl = with_parent_groups();
  const Handle dcpl(H5Pcreate(H5P_DATASET_CREATE), H5Pclose);
  // Every element is written right below; filling the dataset first would write it twice.
  H5Pset_fill_time(dcpl.get(), H5D_FILL_TIME_NEVER);
  const Handle handle(H5Dcreate2(file_, dataset.c_str(), native_type<T>(), file_space.get(), lcpl.get(),
                                 dcpl.get(), H5P_DEFAULT),
                      H5Dclose);
  require_on_all_ranks<WriteError>(handle.valid(), comm_,
                                           path_ + ": cannot create dataset " + quoted(dataset));

  // A dataset without rows has no storage for H5Dwrite to address; every rank knows global_rows,
  // so all skip the transfer together (its checksum is 0, written all the same).
  if (global_rows > 0) {
    const Handle memory = select_rows(file_space.get(), dataset_rank, first, local_rows, ncomp);
    const Handle dxpl = collective_transfer();
    const bool ok =
        H5Dwrite(handle.get(), native_type<T>(), memory.get(), file_space.get(), dxpl.get(), local.data()) >= 0;
    require_on_all_ranks<WriteError>(ok, comm_, path_ + ": cannot write dataset " + quoted(dataset));
  }
  std::uint64_t checksum = rows_checksum(local, ncomp, first);
  MPI_Allreduce(MPI_IN_PLACE, &checksum, 1, MPI_UINT64_T, MPI_SUM, comm_);
  // Stored as int64 (the same bits), which read_attribute_int64 returns unchanged; HDF5 would
  // clamp a uint64 above 2^63 read as int64.
  const auto stored = static_cast<std::int64_t>(checksum);
  write_attribute_on_all_ranks(file_, comm_, path_, dataset, kChecksumAttribute, H5T_NATIVE_INT64, &stored);
}

namespace {

// Collective, after a read_rows of `values` (rows [first, first + count) of `rows`) from the open
// `dataset` named `name` in `path`: throws InputError on every rank when the rows' checksum
// (io/row_checksum.hpp) does not match the stored one.
template <class T>
void verify_rows(hid_t dataset, const std::string& path, const std::string& name, MPI_Comm comm,
                 std::span<const T> values, std::int64_t first, std::int64_t count, std::int64_t rows, int ncomp) {
  const Handle stored_type(H5Dget_type(dataset), H5Tclose);
  // Files written by other programs (or before hvi stored checksums) have none; a read that
  // converts the stored type sees other bytes than were hashed. Both are metadata, the same on
  // every rank, so every rank decides alike.
  if (H5Aexists(dataset, kChecksumAttribute) <= 0 || H5Tequal(stored_type.get(), native_type<T>()) <= 0) return;
  std::int64_t stored = 0;
  const Handle attribute(H5Aopen(dataset, kChecksumAttribute, H5P_DEFAULT), H5Aclose);
  const bool readable = attribute.valid() && H5Aread(attribute.get(), H5T_NATIVE_INT64, &stored) >= 0;
  // Which rows the ranks read together: each the whole dataset (checked alone), or shares that
  // partition it in rank order (checked by the sum of the shares). Other reads are not checked.
  std::array<int, 2> pattern{first == 0 && count == rows, first == exclusive_row_offset(count, comm)};
  std::int64_t total = 0;
  MPI_Allreduce(MPI_IN_PLACE, pattern.data(), 2, MPI_INT, MPI_LAND, comm);
  MPI_Allreduce(&count, &total, 1, MPI_INT64_T, MPI_SUM, comm);
  std::uint64_t sum = rows_checksum(values, ncomp, first);
  if (!pattern[0]) {
    if (!pattern[1] || total != rows) return;
    MPI_Allreduce(MPI_IN_PLACE, &sum, 1, MPI_UINT64_T, MPI_SUM, comm);
  }
  if (!all_ranks(readable && sum == static_cast<std::uint64_t>(stored), comm))
    throw InputError(path + ": dataset " + quoted(name) +
                     " does not match its checksum: the file was damaged or changed after hvi wrote it");
}

}  // namespace

template <class T>
std::vector<T> H5File::read_rows(const std::string& dataset, std::int64_t first, std::int64_t count) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  const Handle handle = open_dataset(file_, path_, dataset);
  const Shape shape = shape_of(handle.get(), path_, dataset);
  // Each rank asks for its own range, so only a reduction makes a bad range throw everywhere.
  const bool in_range = first >= 0 && count >= 0 && count <= shape.rows - first;
  if (!all_ranks(in_range, comm_)) {
    throw InputError(path_ + ": dataset " + quoted(dataset) + " has " + std::to_string(shape.rows) +
                     " rows; a rank asked for rows [" + std::to_string(first) + ", " +
                     std::to_string(first + count) + ")");
  }
  std::vector<T> values(static_cast<std::size_t>(count) * static_cast<std::size_t>(shape.components));
  if (shape.rows == 0) return values;  // no storage to address, as in write_rows; same on all ranks
  const Handle file_space(H5Dget_space(handle.get()), H5Sclose);
  const int dataset_rank = H5Sget_simple_extent_ndims(file_space.get());
  const Handle memory = select_rows(file_space.get(), dataset_rank, first, count, shape.components);
  const Handle dxpl = collective_transfer();
  const bool ok =
      H5Dread(handle.get(), native_type<T>(), memory.get(), file_space.get(), dxpl.get(), values.data()) >= 0;
  require_on_all_ranks<InputError>(ok, comm_, path_ + ": cannot read dataset " + quoted(dataset));
  verify_rows<T>(handle.get(), path_, dataset, comm_, values, first, count, shape.rows, shape.components);
  return values;
}

bool H5File::exists(const std::string& object) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return object_exists(file_, object);
}

std::int64_t H5File::rows(const std::string& dataset) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return shape_of(open_dataset(file_, path_, dataset).get(), path_, dataset).rows;
}

int H5File::components(const std::string& dataset) const {
  const QuietErrors quiet;
  require_open(file_, path_);
  return shape_of(open_dataset(file_, path_, dataset).get(), path_, dataset).components;
}

// The blob is one more table of rows, all of them on rank 0.
void H5File::write_blob(const std::string& dataset, const std::string& bytes) {
  int rank = 0;
  MPI_Comm_rank(comm_, &rank);
  const auto* data = reinterpret_cast<const std::uint8_t*>(bytes.data());
  write_rows<std::uint8_t>(dataset, std::span(data, rank == 0 ? bytes.size() : 0));
}

// Every rank asks for every row in one collective read, which lets the MPI-IO layer read the
// bytes once and pass them on instead of every rank reading the file.
std::string H5File::read_blob(const std::string& dataset) const {
  const std::vector<std::uint8_t> bytes = read_rows<std::uint8_t>(dataset, 0, rows(dataset));
  return {bytes.begin(), bytes.end()};
}

#define HVI_H5FILE_INSTANTIATE(T)                                                   \
  template void H5File::write_rows<T>(const std::string&, std::span<const T>, int); \
  template void H5File::write_rows_once<T>(const std::string&, std::span<const T>, int); \
  template std::vector<T> H5File::read_rows<T>(const std::string&, std::int64_t, std::int64_t) const;
HVI_H5FILE_INSTANTIATE(double)
HVI_H5FILE_INSTANTIATE(float)
HVI_H5FILE_INSTANTIATE(std::int64_t)
HVI_H5FILE_INSTANTIATE(std::uint64_t)
HVI_H5FILE_INSTANTIATE(std::int32_t)
HVI_H5FILE_INSTANTIATE(std::uint8_t)
#undef HVI_H5FILE_INSTANTIATE

}  // namespace hvi::io
