#include "hvi/core/timers.hpp"

#include <array>

namespace hvi {

PetscLogEvent log_event(Phase phase) {
  static const std::array<PetscLogEvent, static_cast<int>(Phase::Count)> events = [] {
    static constexpr const char* names[] = {"hviRebuild",  "hviHalo",    "hviVelGrad", "hviMaterial", "hviForces",
                                            "hviContact", "hviIntegrate", "hviOutput", "hviCheckpoint",
                                            "hviFragments", "hviMetrics", "hviElements"};
    PetscClassId id = 0;
    PetscClassIdRegister("hvi", &id);
    std::array<PetscLogEvent, static_cast<int>(Phase::Count)> e{};
    for (int i = 0; i < static_cast<int>(Phase::Count); ++i) PetscLogEventRegister(names[i], id, &e[i]);
    return e;
  }();
  return events[static_cast<int>(phase)];
}

}  // namespace hvi
