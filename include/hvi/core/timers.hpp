#pragma once
// Phase timers as PETSc log events (docs/design.md "Code style"), so `hvi run deck.toml -log_view` prints where the
// time goes, per phase and per rank.
#include <petsclog.h>

namespace hvi {

enum class Phase {
  Rebuild,            // decomposition, migration, halo plan and neighbour lists
  HaloExchange,       // owner -> ghost updates
  VelocityGradient,   // pair loop 1
  MaterialUpdate,     // stress, EOS, plasticity
  Forces,             // pair loop 2
  Contact,            // walls
  Integrate,          // kick and drift, time step
  Output,             // field outputs, history
  Checkpoint,
  Fragments,          // fragment detection at field outputs
  Metrics,            // impact metrics at the end of a run
  Elements,           // the FE element pass and its assembly
  Count
};

PetscLogEvent log_event(Phase phase);

// Begins the event on construction, ends it on destruction.
class ScopedPhase {
 public:
  explicit ScopedPhase(Phase phase) : event_(log_event(phase)) { PetscLogEventBegin(event_, 0, 0, 0, 0); }
  ~ScopedPhase() { PetscLogEventEnd(event_, 0, 0, 0, 0); }
  ScopedPhase(const ScopedPhase&) = delete;
  ScopedPhase& operator=(const ScopedPhase&) = delete;

 private:
  PetscLogEvent event_;
};

}  // namespace hvi
