#pragma once
// Small helpers shared by tests.
#include <mpi.h>

#include <string>

namespace hvi::test {

int comm_rank(MPI_Comm comm = MPI_COMM_WORLD);
int comm_size(MPI_Comm comm = MPI_COMM_WORLD);

// A fresh, empty directory under the test binary's folder (same name on every rank; rank 0 creates).
std::string scratch_dir(const std::string& name, MPI_Comm comm = MPI_COMM_WORLD);

// hvi run DECK --out OUT --max-steps MAX_STEPS [--restart RESTART] on `comm`.
void run_deck(MPI_Comm comm, const std::string& deck, const std::string& out, int max_steps,
              const std::string& restart = "");
// The newest output_*.h5 of a run folder, and the checkpoint a run wrote at `step`.
std::string last_output(const std::string& dir);
std::string checkpoint_at(const std::string& dir, int step);

// Writes `text` to `path` on rank 0 and waits for it on every rank.
void write_text_file(const std::string& path, const std::string& text, MPI_Comm comm = MPI_COMM_WORLD);

}  // namespace hvi::test

#include <cstdint>
#include <span>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::driver {
class Simulation;
}

namespace hvi::test {

// Parses deck text written to `dir`/`name` (includes resolve against the source tree's decks/).
deck::Model parse_deck_text(const std::string& dir, const std::string& name, const std::string& text,
                            MPI_Comm comm = MPI_COMM_WORLD);

// Particle state gathered on rank 0 of the simulation's communicator, rows sorted by id.
struct GatheredState {
  std::vector<std::uint64_t> id;
  std::vector<double> position;  // [3 N]
  std::vector<double> velocity;  // [3 N], half-step velocities
};
GatheredState gather_state(const driver::Simulation& sim);
// Rows [0, n_owned) of ids and two [3 n] columns gathered on rank 0 of comm, sorted by id (as
// position and velocity). Collective.
GatheredState gather_rows(MPI_Comm comm, std::size_t n_owned, std::span<const std::uint64_t> id,
                          std::span<const double> position, std::span<const double> velocity);
// The same for the FE nodes (half-step velocities); the simulation must have a mesh.
GatheredState gather_nodes(const driver::Simulation& sim);

// The largest distance between a tied particle and where its tie puts it on its face's corners
// now (contact/tied_offset.hpp), checked on rank 0 from every rank's elements, nodes and
// particles; the number of tied particles in *tied. Collective.
double largest_tie_separation(const driver::Simulation& sim, std::int64_t* tied = nullptr);

// sqrt(sum (a-b)^2) / sqrt(sum b^2)
double relative_l2(const std::vector<double>& a, const std::vector<double>& b);
// The same length and the same bits in every entry (0.0 and -0.0 differ, NaNs may match).
bool same_bits(const std::vector<double>& a, const std::vector<double>& b);

}  // namespace hvi::test

namespace hvi::test {
// The particles of an hvi field output file, read on the calling rank alone, sorted by id
// (velocity: the synchronised velocity written there).
GatheredState read_output(const std::string& path);
// The mesh nodes of a field output (/mesh/node_id, node_position, node_velocity), sorted by id.
GatheredState read_mesh_output(const std::string& path);
// Rows of /<group>/<prefix>id, <prefix>position, <prefix>velocity, sorted by id.
GatheredState read_output_rows(const std::string& path, const std::string& group, const std::string& prefix);
}  // namespace hvi::test
