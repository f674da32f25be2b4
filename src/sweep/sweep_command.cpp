// hvi sweep: every combination of the --vary values, each case run (or kept) by case_runner, and
// the cases' metrics tabulated in sweep.csv.
#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "case_runner.hpp"
#include "hvi/core/error.hpp"
#include "hvi/sweep/sweep.hpp"

namespace hvi::sweep {

namespace {

namespace fs = std::filesystem;

// A CSV field: quoted when it holds a comma or a quote (a varied array value).
std::string csv_field(const std::string& text) {
  if (text.find_first_of(",\"") == std::string::npos) return text;
  std::string quoted = "\"";
  for (char c : text) quoted += c == '"' ? std::string("\"\"") : std::string(1, c);
  return quoted + "\"";
}

}  // namespace

int run_sweep_command(int argc, char** argv) {
  try {
    detail::JobSettings job;
    if (const char* mpiexec = std::getenv("HVI_MPIEXEC")) job.mpiexec = mpiexec;
    std::vector<std::string> varies, positional;
    for (int i = 2; i < argc; ++i) {  // argv[1] is "sweep"
      const std::string arg = argv[i];
      if (detail::take_job_option(job, argc, argv, i)) continue;
      if (arg == "--vary") {
        if (i + 1 >= argc) throw InputError({"command line", 0, 0}, arg, "needs a value");
        varies.push_back(argv[++i]);
      } else if (!arg.empty() && arg[0] == '-') {
        throw InputError({"command line", 0, 0}, arg,
                         "unknown option of hvi sweep (--vary, --set, --out, --ranks, --mpiexec, --max-steps)");
      } else {
        positional.push_back(arg);
      }
    }
    if (positional.size() != 1) throw InputError({"command line", 0, 0}, "sweep", "expects exactly one deck");
    job.deck = positional[0];
    detail::check_job(job, "sweep");
    if (varies.empty()) throw InputError({"command line", 0, 0}, "--vary", "hvi sweep needs at least one --vary");
    if (job.out.empty()) job.out = (fs::path("out") / ("sweep_" + fs::path(job.deck).stem().string())).string();

    std::vector<Variation> variations;
    for (const std::string& spec : varies) variations.push_back(parse_variation(spec, job.sets));
    const std::vector<Case> cases = all_cases(variations);
    fs::create_directories(job.out);
    std::cout << "hvi sweep: " << cases.size() << " cases of " << job.deck << " in " << job.out << "\n";

    std::vector<detail::CaseResult> results;
    std::vector<std::string> metric_names;  // every metric seen, in first-seen order
    for (std::size_t k = 0; k < cases.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "case_%03zu", k + 1);
      std::string described;
      for (std::size_t v = 0; v < variations.size(); ++v)
        described += (v ? ", " : "") + variations[v].name + " = " + cases[k][v];
      results.push_back(
          detail::run_case(job, fs::path(job.out) / name, case_overrides(variations, cases[k], job.sets), described));
      for (const auto& [metric, value] : results.back().metrics)
        if (std::find(metric_names.begin(), metric_names.end(), metric) == metric_names.end())
          metric_names.push_back(metric);
    }

    const fs::path table = fs::path(job.out) / "sweep.csv";
    std::ofstream out(table);
    out << "case";
    for (const Variation& variation : variations) out << "," << csv_field(variation.name);
    out << ",exit_code";
    for (const std::string& metric : metric_names) out << "," << metric;
    out << "\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
      out << k + 1;
      for (const std::string& value : cases[k]) out << "," << csv_field(value);
      out << "," << results[k].exit_code;
      std::map<std::string, std::string> by_name(results[k].metrics.begin(), results[k].metrics.end());
      for (const std::string& metric : metric_names) out << "," << (by_name.count(metric) ? by_name[metric] : "");
      out << "\n";
    }
    const auto failed = std::count_if(results.begin(), results.end(), [](const auto& r) { return r.exit_code != 0; });
    std::cout << "hvi sweep: " << table.string() << " (" << cases.size() - failed << " finished, " << failed
              << " failed)\n";
    return failed ? kExitOther : kExitOk;
  } catch (const InputError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace hvi::sweep
