#pragma once
// When field outputs, history rows and checkpoints are due, and what has been written so far
// (saved in checkpoints so a restart continues the numbering and output.xdmf).
#include <cstdint>
#include <string>
#include <vector>

#include "hvi/deck/model.hpp"

namespace hvi::driver {

struct OutputRecord {
  double time = 0.0;
  std::string file;            // relative to the output folder
  std::int64_t particles = 0;
  std::int64_t nodes = 0, elements = 0;  // the mesh (0: none)
};

struct Schedule {
  int output_index = 0;
  double next_output = -1.0;       // < 0: not yet initialised from the interval
  double next_history = -1.0;
  double next_checkpoint = -1.0;
  std::vector<OutputRecord> outputs;
  std::vector<std::string> checkpoints;  // file names, oldest first

  // Each returns true at most once per interval crossing and moves on to the next multiple of the
  // interval after t. An interval of 0 means: outputs only at the start and the end, a history row
  // every step, no periodic checkpoints.
  bool output_due(double t, const deck::OutputSettings& output);
  bool history_due(double t, const deck::OutputSettings& output);
  bool checkpoint_due(double t, const deck::CheckpointSettings& checkpoint);

  // A restart at time t: outputs from t on are forgotten (they will be written again) and the next
  // times are recomputed from the intervals of the deck now in use.
  void resume_at(double t, const deck::OutputSettings& output, const deck::CheckpointSettings& checkpoint);

  std::string encode() const;
  static Schedule decode(const std::string& text);
};

}  // namespace hvi::driver
