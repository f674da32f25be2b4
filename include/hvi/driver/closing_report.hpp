#pragma once
// The lines run.log ends with, after "done:" (docs/output.md run.log): how many elements eroded and
// why, and how much of the internal energy the hourglass control took, per FE body that has one
// (one-point elements, and assumed-strain elements with their spring on), with a warning where a
// body is above the usual 10 % guideline.
#include <string>
#include <vector>

#include "hvi/deck/model.hpp"
#include "hvi/driver/simulation.hpp"

namespace hvi::driver {

// The share of its internal energy above which a body's hourglass energy is reported as a warning
// (LSTC's guideline for one-point elements; the FE issue's target is 5 %).
inline constexpr double kHourglassWarningShare = 0.10;

// "eroded 12 elements: inverted 2, failed 10": the reasons that occurred, in ErosionBits order (an
// element can have two: plastic strain and time step).
std::string describe_erosion(const ErodedElements& eroded);

// The closing lines for the totals at the end of a run: erosion (when any element eroded), the
// hourglass energy (when any FE body has hourglass control) and one warning per body above the
// guideline.
std::vector<std::string> closing_report(const deck::Model& model, const Totals& totals);

}  // namespace hvi::driver
