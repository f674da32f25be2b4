#include "hvi/driver/fault_injection.hpp"

#include <cstdlib>
#include <limits>
#include <stdexcept>

#include "hvi/core/error.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

std::optional<InjectedFault> injected_fault_from_environment() {
  const char* text = std::getenv("HVI_INJECT_FAULT");
  if (text == nullptr || *text == '\0') return std::nullopt;
  const std::string value = text;
  const auto bad = [&value]() {
    return InputError({"environment", 0, 0}, "HVI_INJECT_FAULT",
                      "expected KIND:RANK:STEP with KIND nan or throw, got '" + value + "'");
  };
  const auto first = value.find(':');
  const auto second = first == std::string::npos ? first : value.find(':', first + 1);
  if (second == std::string::npos) throw bad();
  InjectedFault fault;
  const std::string kind = value.substr(0, first);
  if (kind == "nan") {
    fault.kind = InjectedFault::Kind::Nan;
  } else if (kind == "throw") {
    fault.kind = InjectedFault::Kind::Throw;
  } else {
    throw bad();
  }
  try {
    std::size_t used = 0;
    const std::string rank = value.substr(first + 1, second - first - 1), step = value.substr(second + 1);
    fault.rank = std::stoi(rank, &used);
    if (used != rank.size() || fault.rank < 0) throw bad();
    fault.step = std::stoll(step, &used);
    if (used != step.size() || fault.step < 0) throw bad();
  } catch (const std::logic_error&) {
    throw bad();
  }
  return fault;
}

void inject_fault(const InjectedFault& fault, Simulation& sim, int rank) {
  if (rank != fault.rank || sim.clock().step != fault.step) return;
  if (fault.kind == InjectedFault::Kind::Throw)
    throw std::runtime_error("injected fault (HVI_INJECT_FAULT) at step " + std::to_string(fault.step));
  constexpr double nan = std::numeric_limits<double>::quiet_NaN();
  sph::ParticleSet& p = sim.particles();
  if (p.n_owned == 0) throw std::runtime_error("HVI_INJECT_FAULT=nan: rank " + std::to_string(rank) + " owns no particle");
  p.f64(p.col.internal_energy)[0] = nan;
}

}  // namespace hvi::driver
