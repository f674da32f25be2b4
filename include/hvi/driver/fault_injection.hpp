#pragma once
// Faults a test injects into a run to check that every rank stops cleanly when one rank fails
// alone (tests/integration/faults.sh, docs/design.md "Faults"). The environment variable
//   HVI_INJECT_FAULT=KIND:RANK:STEP
// makes rank RANK, at the top of step STEP, either
//   nan    set its first particle's internal energy to NaN, as an unstable update would (the
//          rank must own a particle);
//   throw  throw std::runtime_error, as an allocation failure or a bug would.
// Unset, nothing happens; users never set it. A malformed value is an InputError (exit 2).
#include <cstdint>
#include <optional>
#include <string>

namespace hvi::driver {

class Simulation;

struct InjectedFault {
  enum class Kind { Nan, Throw } kind = Kind::Nan;
  int rank = 0;
  std::int64_t step = 0;
};

std::optional<InjectedFault> injected_fault_from_environment();

// Called by every rank at the top of every step; acts on the rank and step of `fault` only.
void inject_fault(const InjectedFault& fault, Simulation& sim, int rank);

}  // namespace hvi::driver
