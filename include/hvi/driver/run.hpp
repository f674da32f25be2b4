#pragma once
// `hvi run` and `hvi check` (docs/design.md "Command line"): deck to model, the time loop with its
// output, history and checkpoint schedule (docs/output.md), restarts, the progress line.
#include <mpi.h>

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::driver {

struct RunOptions {
  std::string deck;
  std::optional<std::string> out_dir;          // --out
  std::optional<std::string> restart;          // --restart CHECKPOINT
  std::optional<std::int64_t> max_steps;       // --max-steps (overrides [run] max_steps)
  std::vector<std::string> overrides;          // --set PATH=VALUE, in order (deck::ParseOptions)
};

// Parses and validates the deck on every rank (files read on rank 0, see collective_file.hpp).
// With a checkpoint, the model (materials, bodies, conditions) comes from the checkpoint's stored
// deck and only [run], [output] and [checkpoint] from the deck given now.
deck::Model load_model(const RunOptions& options, MPI_Comm comm);

// Runs to the end: kExitOk. SIGTERM or SIGINT (what a batch system sends before the wall-clock
// limit, or Ctrl-C) on any rank stops every rank at the start of the same step, after a checkpoint
// of it: kExitStopped. Throws InputError for bad input, NumericalError after writing an emergency
// checkpoint.
int run(const RunOptions& options, MPI_Comm comm);

// Prints the model summary of `hvi check` (rank 0) after validating the deck.
void check(const RunOptions& options, MPI_Comm comm);

}  // namespace hvi::driver
