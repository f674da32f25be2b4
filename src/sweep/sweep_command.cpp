// hvi sweep: runs each case as its own `hvi run` job (through mpirun for --ranks above 1), skips the
// cases a previous sweep finished, and tabulates every case's metrics.csv in sweep.csv.
#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>
#include <optional>
#include <sstream>

#include "hvi/core/error.hpp"
#include "hvi/sweep/sweep.hpp"

extern char** environ;

namespace hvi::sweep {

namespace {

namespace fs = std::filesystem;

struct SweepCommandLine {
  std::string deck;
  std::vector<std::string> varies;
  std::vector<std::string> sets;
  std::string out;
  int ranks = 1;
  std::string mpiexec = "mpirun";
  std::optional<std::string> max_steps;
};

SweepCommandLine parse_sweep_command_line(int argc, char** argv) {
  SweepCommandLine cl;
  if (const char* mpiexec = std::getenv("HVI_MPIEXEC")) cl.mpiexec = mpiexec;
  std::vector<std::string> positional;
  for (int i = 2; i < argc; ++i) {  // argv[1] is "sweep"
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw InputError({"command line", 0, 0}, arg, "needs a value");
      return argv[++i];
    };
    if (arg == "--vary") {
      cl.varies.push_back(value());
    } else if (arg == "--set") {
      cl.sets.push_back(value());
    } else if (arg == "--out") {
      cl.out = value();
    } else if (arg == "--mpiexec") {
      cl.mpiexec = value();
    } else if (arg == "--max-steps") {
      cl.max_steps = value();
    } else if (arg == "--ranks") {
      const std::string text = value();
      char* end = nullptr;
      const long n = std::strtol(text.c_str(), &end, 10);
      if (text.empty() || *end != '\0' || n < 1 || n > 100000)
        throw InputError({"command line", 0, 0}, arg, "expected a rank count of at least 1, got '" + text + "'");
      cl.ranks = static_cast<int>(n);
    } else if (!arg.empty() && arg[0] == '-') {
      throw InputError({"command line", 0, 0}, arg,
                       "unknown option of hvi sweep (--vary, --set, --out, --ranks, --mpiexec, --max-steps)");
    } else {
      positional.push_back(arg);
    }
  }
  if (positional.size() != 1) throw InputError({"command line", 0, 0}, "sweep", "expects exactly one deck");
  cl.deck = positional[0];
  if (cl.varies.empty()) throw InputError({"command line", 0, 0}, "--vary", "hvi sweep needs at least one --vary");
  if (cl.out.empty()) cl.out = (fs::path("out") / ("sweep_" + fs::path(cl.deck).stem().string())).string();
  return cl;
}

// The path of this executable, to run the cases with the same hvi.
std::string own_executable() {
  std::error_code error;
  const fs::path self = fs::read_symlink("/proc/self/exe", error);
  return error ? std::string("hvi") : self.string();
}

// Runs the command with stdout and stderr to `log`; its exit code (128 + N for a signal N).
int run_job(const std::vector<std::string>& command, const std::string& log) {
  std::vector<char*> args;
  for (const std::string& word : command) args.push_back(const_cast<char*>(word.c_str()));
  args.push_back(nullptr);
  posix_spawn_file_actions_t actions;
  posix_spawn_file_actions_init(&actions);
  posix_spawn_file_actions_addopen(&actions, STDOUT_FILENO, log.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644);
  posix_spawn_file_actions_adddup2(&actions, STDOUT_FILENO, STDERR_FILENO);
  pid_t pid = 0;
  const int spawned = posix_spawnp(&pid, args[0], &actions, nullptr, args.data(), environ);
  posix_spawn_file_actions_destroy(&actions);
  if (spawned != 0) return 127;
  int status = 0;
  while (waitpid(pid, &status, 0) < 0) {
    if (errno != EINTR) return 127;
  }
  if (WIFEXITED(status)) return WEXITSTATUS(status);
  return WIFSIGNALED(status) ? 128 + WTERMSIG(status) : 1;
}

// What identifies a case in its folder: the deck and its --set options, one per line.
std::string case_stamp(const std::string& deck, const std::vector<std::string>& overrides) {
  std::string stamp = "deck " + deck + "\n";
  for (const std::string& set : overrides) stamp += "set " + set + "\n";
  return stamp;
}

std::string read_text(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv (docs/output.md): "metric,value,unit,meaning" rows; name -> value as written.
std::vector<std::pair<std::string, std::string>> read_metrics(const fs::path& path) {
  std::vector<std::pair<std::string, std::string>> metrics;
  std::ifstream in(path);
  std::string line;
  std::getline(in, line);  // the header
  while (std::getline(in, line)) {
    const auto first = line.find(',');
    if (first == std::string::npos) continue;
    const auto second = line.find(',', first + 1);
    metrics.emplace_back(line.substr(0, first), line.substr(first + 1, second - first - 1));
  }
  return metrics;
}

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
    // Each case is an MPI job of its own; under mpirun every rank would run the whole sweep.
    if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK"))
      throw InputError({"command line", 0, 0}, "sweep",
                       "run hvi sweep without mpirun: it starts each case itself (--ranks N runs each on N ranks)");
    const SweepCommandLine cl = parse_sweep_command_line(argc, argv);
    if (!fs::is_regular_file(cl.deck)) throw InputError({cl.deck, 0, 0}, "", "cannot read deck file");
    std::vector<Variation> variations;
    for (const std::string& spec : cl.varies) variations.push_back(parse_variation(spec, cl.sets));
    const std::vector<Case> cases = all_cases(variations);
    fs::create_directories(cl.out);
    const std::string hvi = own_executable();
    std::cout << "hvi sweep: " << cases.size() << " cases of " << cl.deck << " in " << cl.out << "\n";

    std::vector<int> codes;
    std::vector<std::vector<std::pair<std::string, std::string>>> metrics;
    std::vector<std::string> metric_names;  // every metric seen, in first-seen order
    for (std::size_t k = 0; k < cases.size(); ++k) {
      char name[32];
      std::snprintf(name, sizeof name, "case_%03zu", k + 1);
      const fs::path folder = fs::path(cl.out) / name;
      const std::vector<std::string> overrides = case_overrides(variations, cases[k], cl.sets);
      const std::string stamp = case_stamp(cl.deck, overrides);
      std::string described;
      for (std::size_t v = 0; v < variations.size(); ++v)
        described += (v ? ", " : "") + variations[v].name + " = " + cases[k][v];
      int code = 0;
      if (fs::exists(folder / "sweep_case.txt") && read_text(folder / "sweep_case.txt") == stamp + "exit 0\n") {
        std::cout << "  " << name << " (" << described << "): finished before, kept\n";
      } else {
        std::vector<std::string> command;
        if (cl.ranks > 1) command = {cl.mpiexec, "-n", std::to_string(cl.ranks)};
        command.insert(command.end(), {hvi, "run", cl.deck, "--out", folder.string()});
        for (const std::string& set : overrides) command.insert(command.end(), {"--set", set});
        if (cl.max_steps) command.insert(command.end(), {"--max-steps", *cl.max_steps});
        fs::create_directories(folder);
        fs::remove(folder / "sweep_case.txt");
        std::cout << "  " << name << " (" << described << "): running" << std::flush;
        code = run_job(command, (fs::path(cl.out) / (std::string(name) + ".log")).string());
        std::cout << (code == 0 ? ", done\n" : ", failed with exit code " + std::to_string(code) + " (see " +
                                                   (fs::path(cl.out) / (std::string(name) + ".log")).string() + ")\n");
        std::ofstream(folder / "sweep_case.txt") << stamp << "exit " << code << "\n";
      }
      codes.push_back(code);
      metrics.push_back(code == 0 ? read_metrics(folder / "metrics.csv") : decltype(metrics)::value_type{});
      for (const auto& [metric, value] : metrics.back())
        if (std::find(metric_names.begin(), metric_names.end(), metric) == metric_names.end())
          metric_names.push_back(metric);
    }

    const fs::path table = fs::path(cl.out) / "sweep.csv";
    std::ofstream out(table);
    out << "case";
    for (const Variation& variation : variations) out << "," << csv_field(variation.name);
    out << ",exit_code";
    for (const std::string& metric : metric_names) out << "," << metric;
    out << "\n";
    for (std::size_t k = 0; k < cases.size(); ++k) {
      out << k + 1;
      for (const std::string& value : cases[k]) out << "," << csv_field(value);
      out << "," << codes[k];
      std::map<std::string, std::string> by_name(metrics[k].begin(), metrics[k].end());
      for (const std::string& metric : metric_names) out << "," << (by_name.count(metric) ? by_name[metric] : "");
      out << "\n";
    }
    const auto failed = std::count_if(codes.begin(), codes.end(), [](int c) { return c != 0; });
    std::cout << "hvi sweep: " << table.string() << " (" << cases.size() - failed << " finished, " << failed
              << " failed)\n";
    return failed ? kExitOther : kExitOk;
  } catch (const InputError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace hvi::sweep
