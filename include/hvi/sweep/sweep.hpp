#pragma once
// hvi sweep (docs/sweep.md): one deck run over the combinations of a few varied keys, each case an
// ordinary `hvi run --set ...` in a folder of its own, the cases' metrics in one table.
#include <string>
#include <utility>
#include <vector>

namespace hvi::sweep {

// One --vary: a deck path (body.projectile.spacing) or a variable (a name without a dot that the
// --set values use as {name}), and its values as TOML text.
struct Variation {
  std::string name;
  std::vector<std::string> values;
  bool variable = false;  // used as {name} in a --set value, not set as a deck key itself
};

// "NAME=START:STOP:STEP" (numbers, STOP included when the steps reach it within 1e-9 of a step) or
// "NAME=V1,V2,..." (TOML values; with a ';' anywhere the list is split at ';' instead, for arrays:
// "body.b.velocity=[0, 0, 1];[0, 0, 2]"). A NAME that some --set value uses as {NAME} is a
// variable. Throws InputError naming --vary.
Variation parse_variation(const std::string& spec, const std::vector<std::string>& sets);

// A case: the value of each variation, in the order the variations were given.
using Case = std::vector<std::string>;

// Every combination, the first variation outermost (it changes slowest).
std::vector<Case> all_cases(const std::vector<Variation>& variations);

// The --set options of one case: the fixed ones with each {variable} replaced by its value, then
// one PATH=VALUE per varied deck path.
std::vector<std::string> case_overrides(const std::vector<Variation>& variations, const Case& values,
                                        const std::vector<std::string>& sets);

// `hvi sweep DECK ...` (docs/sweep.md); runs without MPI: each case is a separate `hvi run` job.
// Returns the exit code: 0 when every case finished, 1 when one failed, 2 on bad input.
int run_sweep_command(int argc, char** argv);

// `hvi v50 DECK --low V --high V ...` (docs/sweep.md "The ballistic limit"): bisection on
// metrics.csv's `perforated`, each shot a case as in a sweep, and the Recht-Ipson fit. Without MPI.
// Returns 0, 1 when a shot failed or the bracket does not hold, 2 on bad input.
int run_v50_command(int argc, char** argv);

}  // namespace hvi::sweep
