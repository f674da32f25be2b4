#include "hvi/io/checkpoint.hpp"

#include <filesystem>
#include <stdexcept>

#include "hvi/core/error.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/io/row_checksum.hpp"

namespace hvi::io {

namespace {

template <class T>
void write_column(H5File& file, const std::string& group, const FieldTable& table, int c, std::size_t n) {
  const auto data = table.get<T>(c);
  file.write_rows<T>("/" + group + "/" + table.info(c).name, data.first(n * table.info(c).components),
                     table.info(c).components);
}

template <class T>
void read_column(const H5File& file, const std::string& group, FieldTable& table, int c, std::int64_t first,
                 std::int64_t count) {
  const std::string dataset = "/" + group + "/" + table.info(c).name;
  if (file.components(dataset) != table.info(c).components)
    throw InputError(file.path() + ": dataset " + dataset + " has the wrong number of components");
  const std::vector<T> values = file.read_rows<T>(dataset, first, count);
  auto out = table.get<T>(c);
  std::copy(values.begin(), values.end(), out.begin());
}

template <class Fn>
void dispatch(FieldType type, Fn&& fn) {
  switch (type) {
    case FieldType::F64: fn(double{}); return;
    case FieldType::I32: fn(std::int32_t{}); return;
    case FieldType::I64: fn(std::int64_t{}); return;
    case FieldType::U64: fn(std::uint64_t{}); return;
    case FieldType::U8: fn(std::uint8_t{}); return;
  }
}

// The root attributes' checksum (the datasets carry their own, io/row_checksum.hpp): every
// number of the meta data and the deck digest, in a fixed order.
std::uint64_t meta_checksum(const CheckpointMeta& meta) {
  std::vector<double> numbers = {meta.time, static_cast<double>(meta.step), meta.dt_prev, meta.dt, meta.external_work,
                                 meta.initial_total_energy, meta.energy_scale, meta.hourglass_energy,
                                 meta.contact_work, meta.contact_time_step, meta.tie_work,
                                 static_cast<double>(meta.ties_released)};
  numbers.insert(numbers.end(), meta.body_hourglass_energy.begin(), meta.body_hourglass_energy.end());
  std::uint64_t sum = rows_checksum(std::span<const double>(numbers), 1, 0);
  sum += row_hash(reinterpret_cast<const unsigned char*>(meta.digest.data()), meta.digest.size(), numbers.size());
  return sum;
}

constexpr const char* kMetaChecksum = "meta_checksum";

}  // namespace

std::string encode_sources(const std::vector<std::pair<std::string, std::string>>& sources) {
  std::string out;
  for (const auto& [name, text] : sources) {
    out += std::to_string(name.size()) + ":" + name;
    out += std::to_string(text.size()) + ":" + text;
  }
  return out;
}

std::vector<std::pair<std::string, std::string>> decode_sources(const std::string& bytes) {
  std::vector<std::pair<std::string, std::string>> sources;
  std::size_t pos = 0;
  // Each item is "<decimal length>:<bytes>"; anything else is a corrupt (or foreign) file.
  auto next = [&]() {
    const std::size_t colon = bytes.find(':', pos);
    if (colon == std::string::npos || colon == pos || colon - pos > 19)
      throw InputError("checkpoint: corrupt deck sources");
    std::size_t length = 0;
    for (std::size_t i = pos; i < colon; ++i) {
      if (bytes[i] < '0' || bytes[i] > '9') throw InputError("checkpoint: corrupt deck sources");
      length = 10 * length + static_cast<std::size_t>(bytes[i] - '0');
    }
    if (length > bytes.size() - colon - 1) throw InputError("checkpoint: corrupt deck sources");
    std::string item = bytes.substr(colon + 1, length);
    pos = colon + 1 + length;
    return item;
  };
  while (pos < bytes.size()) {
    std::string name = next();
    std::string text = next();
    sources.emplace_back(std::move(name), std::move(text));
  }
  return sources;
}

void write_checkpoint(const std::string& path, MPI_Comm comm, const FieldTable& table, std::size_t n_owned,
                      const CheckpointMeta& meta) {
  write_checkpoint(path, comm, {{"state", &table, n_owned}}, meta);
}

void write_checkpoint(const std::string& path, MPI_Comm comm, const std::vector<CheckpointTable>& tables,
                      const CheckpointMeta& meta) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const std::string temporary = path + ".tmp";
  {
    H5File file = H5File::create(temporary, comm);
    file.write_attribute("/", "time", meta.time);
    file.write_attribute("/", "step", meta.step);
    file.write_attribute("/", "dt_prev", meta.dt_prev);
    file.write_attribute("/", "dt", meta.dt);
    file.write_attribute("/", "external_work", meta.external_work);
    file.write_attribute("/", "initial_total_energy", meta.initial_total_energy);
    file.write_attribute("/", "energy_scale", meta.energy_scale);
    file.write_attribute("/", "hourglass_energy", meta.hourglass_energy);
    for (std::size_t b = 0; b < meta.body_hourglass_energy.size(); ++b)
      file.write_attribute("/", "hourglass_energy_body_" + std::to_string(b), meta.body_hourglass_energy[b]);
    file.write_attribute("/", "contact_work", meta.contact_work);
    file.write_attribute("/", "contact_time_step", meta.contact_time_step);
    file.write_attribute("/", "tie_work", meta.tie_work);
    file.write_attribute("/", "ties_released", meta.ties_released);
    file.write_attribute("/", "deck_digest", meta.digest);
    file.write_attribute("/", "ranks", size);
    file.write_attribute("/", "hvi_version", std::string(HVI_VERSION));
    file.write_attribute("/", kMetaChecksum, static_cast<std::int64_t>(meta_checksum(meta)));
    for (const CheckpointTable& t : tables)
      for (int c = 0; c < t.table->column_count(); ++c) {
        if (!(t.table->info(c).flags & kPersistent)) continue;
        dispatch(t.table->info(c).type,
                 [&](auto tag) { write_column<decltype(tag)>(file, t.group, *t.table, c, t.n_owned); });
      }
    file.write_blob("/deck/sources", encode_sources(meta.sources));
    file.write_blob("/driver/schedule", meta.schedule);
    file.close();
  }
  int ok = 1;
  if (rank == 0) {
    std::error_code error;
    std::filesystem::rename(temporary, path, error);
    ok = !error;
  }
  MPI_Bcast(&ok, 1, MPI_INT, 0, comm);
  if (!ok) throw WriteError("cannot rename " + temporary + " to " + path);
}

CheckpointMeta read_checkpoint_meta(const std::string& path, MPI_Comm comm) {
  const H5File file = H5File::open_read(path, comm);
  if (!file.has_attribute("/", "deck_digest") || !file.exists("/deck/sources"))
    throw InputError(path + ": no /deck/sources (a field output, or not written by hvi?)");
  CheckpointMeta meta;
  meta.time = file.read_attribute_double("/", "time");
  meta.step = file.read_attribute_int64("/", "step");
  meta.dt_prev = file.read_attribute_double("/", "dt_prev");
  meta.dt = file.read_attribute_double("/", "dt");
  meta.external_work = file.read_attribute_double("/", "external_work");
  meta.initial_total_energy = file.read_attribute_double("/", "initial_total_energy");
  meta.energy_scale = file.read_attribute_double("/", "energy_scale");
  if (file.has_attribute("/", "hourglass_energy"))
    meta.hourglass_energy = file.read_attribute_double("/", "hourglass_energy");
  for (std::size_t b = 0; file.has_attribute("/", "hourglass_energy_body_" + std::to_string(b)); ++b)
    meta.body_hourglass_energy.push_back(file.read_attribute_double("/", "hourglass_energy_body_" + std::to_string(b)));
  if (file.has_attribute("/", "contact_work")) {
    meta.contact_work = file.read_attribute_double("/", "contact_work");
    meta.contact_time_step = file.read_attribute_double("/", "contact_time_step");
  }
  if (file.has_attribute("/", "tie_work")) {
    meta.tie_work = file.read_attribute_double("/", "tie_work");
    meta.ties_released = file.read_attribute_int64("/", "ties_released");
  }
  meta.digest = file.read_attribute_string("/", "deck_digest");
  if (file.has_attribute("/", kMetaChecksum) &&
      static_cast<std::uint64_t>(file.read_attribute_int64("/", kMetaChecksum)) != meta_checksum(meta))
    throw InputError(path + ": its attributes (time, step, energies) do not match their checksum: the file was "
                            "damaged or changed after hvi wrote it");
  meta.sources = decode_sources(file.read_blob("/deck/sources"));
  meta.schedule = file.read_blob("/driver/schedule");
  return meta;
}

void read_checkpoint_rows(const std::string& path, MPI_Comm comm, FieldTable& table, std::size_t& n_owned,
                          const std::string& group) {
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  const H5File file = H5File::open_read(path, comm);
  const std::int64_t total = file.rows("/" + group + "/id");
  const std::int64_t first = total * rank / size;
  const std::int64_t count = total * (rank + 1) / size - first;
  table.resize(0);
  table.resize(static_cast<std::size_t>(count));
  for (int c = 0; c < table.column_count(); ++c) {
    if (!(table.info(c).flags & kPersistent)) continue;
    dispatch(table.info(c).type, [&](auto tag) { read_column<decltype(tag)>(file, group, table, c, first, count); });
  }
  n_owned = static_cast<std::size_t>(count);
}

bool checkpoint_has_group(const std::string& path, MPI_Comm comm, const std::string& group) {
  return H5File::open_read(path, comm).exists("/" + group);
}

}  // namespace hvi::io
