#pragma once
// What hvi sweep and hvi v50 share: their common options, and one case run as an `hvi run --set`
// job of its own in its folder, kept when a previous run of the same case finished.
#include <filesystem>
#include <optional>
#include <string>
#include <utility>
#include <vector>

namespace hvi::sweep::detail {

struct JobSettings {
  std::string deck;
  std::vector<std::string> sets;  // --set, as given (may hold {variables})
  std::string out;                // --out
  int ranks = 1;                  // --ranks: each case through `mpiexec -n ranks`, or directly for 1
  std::string mpiexec = "mpirun"; // --mpiexec, or $HVI_MPIEXEC
  std::optional<std::string> max_steps;
};

// Takes argv[i] (and its value) when it is one of the shared options; false when it is not.
bool take_job_option(JobSettings& job, int argc, char** argv, int& i);

// Refuses to run under mpirun (every rank would run every case) and a deck that is not a file.
void check_job(const JobSettings& job, const std::string& command);

struct CaseResult {
  int exit_code = 0;
  bool kept = false;  // finished by an earlier run of the same case
  std::vector<std::pair<std::string, std::string>> metrics;  // metrics.csv: name, value as written
};

// Runs (or keeps) the case in `folder` with these --set options; what it printed goes to
// `folder`.log. Prints one line "  NAME (DESCRIBED): running, done" (or kept / failed).
CaseResult run_case(const JobSettings& job, const std::filesystem::path& folder, const std::vector<std::string>& overrides,
                    const std::string& described);

// The shortest decimal text that reads back as x ("650", "187.5", "1e-06").
std::string number_text(double x);

}  // namespace hvi::sweep::detail
