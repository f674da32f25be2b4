#pragma once
// The model summary `hvi check` prints: bodies with particle counts, masses and momenta, walls,
// conditions, the estimated time step and number of steps.
#include <string>

#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

void print_model_summary(const deck::Model& model, const Simulation& sim);

// One line for how a pair of bodies meets (run.log and hvi check), e.g.
// "contact sphere / plate: penalty, scale 1, damping 0, friction 0 (default)".
std::string describe_contact(const deck::Model& model, const deck::ContactPair& pair);

}  // namespace hvi::driver
