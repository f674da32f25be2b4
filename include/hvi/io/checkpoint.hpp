#pragma once
// Checkpoint files (docs/output.md "checkpoint_<step>.h5"): the complete state of a run, so that a restart
// on any number of ranks continues it exactly. Layout:
//   /state/<column>     every persistent column of the particle table, one row per particle
//   /mesh_nodes/<column>, /mesh_elements/<column>
//                       the same for the FE node and element tables (runs with FE bodies only;
//                       element connectivity as global node ids)
//   /deck/sources       the deck's files (names and texts), from which the restart rebuilds the model
//   /driver/schedule    the output/history/checkpoint schedule (opaque text owned by the driver)
//   attributes on "/":  time, step, dt_prev, dt, external_work, initial_total_energy, energy_scale,
//                       hourglass_energy, contact_work, contact_time_step, tie_work (absent from
//                       files of older versions: 0), deck_digest, ranks, hvi_version, and
//                       meta_checksum over the numbers and the digest; each dataset carries its
//                       rows' checksum (io/row_checksum.hpp), so a damaged file is refused
// The file is written as <path>.tmp and renamed once complete, so a checkpoint on disk is never
// half-written.
#include <mpi.h>

#include <string>
#include <utility>
#include <vector>

#include "hvi/core/field_table.hpp"

namespace hvi::io {

struct CheckpointMeta {
  double time = 0.0;
  std::int64_t step = 0;
  double dt_prev = 0.0;
  double dt = 0.0;
  double external_work = 0.0;
  double initial_total_energy = 0.0;
  double energy_scale = 0.0;
  double hourglass_energy = 0.0;
  std::vector<double> body_hourglass_energy;  // per body index (attributes hourglass_energy_body_<k>)
  double contact_work = 0.0;        // segment contact: work done so far, and dt_c of 4.2.8
  double contact_time_step = 0.0;
  double tie_work = 0.0;            // ties: work done on the nodes so far
  std::int64_t ties_released = 0;   // ties: particles released by erosion so far
  std::string digest;
  std::string schedule;
  std::vector<std::pair<std::string, std::string>> sources;
};

// One table of a checkpoint: rows [0, n_owned) of its persistent columns under /<group>/.
struct CheckpointTable {
  std::string group;
  const FieldTable* table = nullptr;
  std::size_t n_owned = 0;
};

// Collective. The particle table under /state.
void write_checkpoint(const std::string& path, MPI_Comm comm, const FieldTable& table, std::size_t n_owned,
                      const CheckpointMeta& meta);
// Collective. Every table under its group (the particles' group is "state").
void write_checkpoint(const std::string& path, MPI_Comm comm, const std::vector<CheckpointTable>& tables,
                      const CheckpointMeta& meta);

// Collective. Everything but the rows.
CheckpointMeta read_checkpoint_meta(const std::string& path, MPI_Comm comm);

// Collective. This rank's share of the rows ([N r / P, N (r+1) / P)) of /<group> into the persistent
// columns of `table` (matched by name; a column missing from the file is an InputError). Sets n_owned.
void read_checkpoint_rows(const std::string& path, MPI_Comm comm, FieldTable& table, std::size_t& n_owned,
                          const std::string& group = "state");

// Collective. Whether the checkpoint holds /<group> (e.g. "mesh_elements").
bool checkpoint_has_group(const std::string& path, MPI_Comm comm, const std::string& group);

// Length-prefixed encoding of (name, text) pairs, used for the deck sources.
std::string encode_sources(const std::vector<std::pair<std::string, std::string>>& sources);
std::vector<std::pair<std::string, std::string>> decode_sources(const std::string& bytes);

}  // namespace hvi::io
