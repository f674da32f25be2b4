#include "hvi/driver/schedule.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>

#include "hvi/core/error.hpp"

namespace hvi::driver {

namespace {

// The first multiple of `interval` strictly after t (with a relative tolerance, so that a time that
// landed on a multiple up to round-off counts as having reached it).
double next_multiple(double t, double interval) {
  return (std::floor(t / interval * (1.0 + 1e-12) + 1e-9) + 1.0) * interval;
}

bool due(double t, double interval, double& next) {
  if (!(interval > 0.0)) return false;
  if (next < 0.0) next = interval;
  if (t < next * (1.0 - 1e-12)) return false;
  next = next_multiple(t, interval);
  return true;
}

}  // namespace

bool Schedule::output_due(double t, const deck::OutputSettings& output) { return due(t, output.interval, next_output); }

bool Schedule::history_due(double t, const deck::OutputSettings& output) {
  if (!(output.history_interval > 0.0)) return true;
  return due(t, output.history_interval, next_history);
}

bool Schedule::checkpoint_due(double t, const deck::CheckpointSettings& checkpoint) {
  return checkpoint.interval && due(t, *checkpoint.interval, next_checkpoint);
}

void Schedule::resume_at(double t, const deck::OutputSettings& output, const deck::CheckpointSettings& checkpoint) {
  std::vector<OutputRecord> kept;
  for (const OutputRecord& r : outputs)
    if (r.time < t) kept.push_back(r);
  outputs = kept;
  next_output = output.interval > 0.0 ? next_multiple(t, output.interval) : -1.0;
  next_history = output.history_interval > 0.0 ? next_multiple(t, output.history_interval) : -1.0;
  next_checkpoint = checkpoint.interval ? next_multiple(t, *checkpoint.interval) : -1.0;
}

std::string Schedule::encode() const {
  std::ostringstream out;
  char line[512];
  std::snprintf(line, sizeof line, "output_index %d\n", output_index);
  out << line;
  for (const OutputRecord& r : outputs) {
    std::snprintf(line, sizeof line, "output %.17g %lld %s\n", r.time, static_cast<long long>(r.particles),
                  r.file.c_str());
    out << line;
    // The mesh of the output on a line of its own, so that schedules of particle-only versions read.
    if (r.elements > 0) {
      std::snprintf(line, sizeof line, "mesh %lld %lld\n", static_cast<long long>(r.nodes),
                    static_cast<long long>(r.elements));
      out << line;
    }
  }
  for (const std::string& c : checkpoints) out << "checkpoint " << c << '\n';
  return out.str();
}

Schedule Schedule::decode(const std::string& text) {
  Schedule s;
  std::istringstream in(text);
  std::string word;
  while (in >> word) {
    if (word == "output_index") {
      in >> s.output_index;
    } else if (word == "output") {
      OutputRecord r;
      long long particles = 0;
      in >> r.time >> particles >> r.file;
      r.particles = particles;
      s.outputs.push_back(r);
    } else if (word == "mesh" && !s.outputs.empty()) {
      long long nodes = 0, elements = 0;
      in >> nodes >> elements;
      s.outputs.back().nodes = nodes;
      s.outputs.back().elements = elements;
    } else if (word == "checkpoint") {
      std::string name;
      in >> name;
      s.checkpoints.push_back(name);
    } else {
      throw InputError("checkpoint: corrupt schedule entry '" + word + "'");
    }
  }
  return s;
}

}  // namespace hvi::driver
