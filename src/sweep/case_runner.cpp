#include "case_runner.hpp"

#include <fcntl.h>
#include <spawn.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <iostream>
#include <sstream>

#include "hvi/core/error.hpp"

extern char** environ;

namespace hvi::sweep::detail {

namespace {

namespace fs = std::filesystem;

// The path of this executable, so that the cases run with the same hvi.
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

std::string text_of_file(const fs::path& path) {
  std::ifstream in(path);
  std::stringstream text;
  text << in.rdbuf();
  return text.str();
}

// metrics.csv (docs/output.md): "metric,value,unit,meaning" rows.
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

}  // namespace

bool take_job_option(JobSettings& job, int argc, char** argv, int& i) {
  const std::string arg = argv[i];
  if (arg != "--set" && arg != "--out" && arg != "--mpiexec" && arg != "--max-steps" && arg != "--ranks") return false;
  if (i + 1 >= argc) throw InputError({"command line", 0, 0}, arg, "needs a value");
  const std::string value = argv[++i];
  if (arg == "--set") job.sets.push_back(value);
  if (arg == "--out") job.out = value;
  if (arg == "--mpiexec") job.mpiexec = value;
  if (arg == "--max-steps") job.max_steps = value;
  if (arg == "--ranks") {
    char* end = nullptr;
    const long n = std::strtol(value.c_str(), &end, 10);
    if (value.empty() || *end != '\0' || n < 1 || n > 100000)
      throw InputError({"command line", 0, 0}, arg, "expected a rank count of at least 1, got '" + value + "'");
    job.ranks = static_cast<int>(n);
  }
  return true;
}

void check_job(const JobSettings& job, const std::string& command) {
  if (std::getenv("OMPI_COMM_WORLD_SIZE") || std::getenv("PMI_SIZE") || std::getenv("PMIX_RANK"))
    throw InputError({"command line", 0, 0}, command,
                     "run hvi " + command + " without mpirun: it starts each case itself (--ranks N runs each on N ranks)");
  if (!fs::is_regular_file(job.deck)) throw InputError({job.deck, 0, 0}, "", "cannot read deck file");
}

CaseResult run_case(const JobSettings& job, const fs::path& folder, const std::vector<std::string>& overrides,
                    const std::string& described) {
  const std::string name = folder.filename().string();
  const std::string stamp = case_stamp(job.deck, overrides);
  const std::string log = folder.string() + ".log";
  CaseResult result;
  if (fs::exists(folder / "sweep_case.txt") && text_of_file(folder / "sweep_case.txt") == stamp + "exit 0\n") {
    std::cout << "  " << name << " (" << described << "): finished before, kept\n";
    result.kept = true;
  } else {
    std::vector<std::string> command;
    if (job.ranks > 1) command = {job.mpiexec, "-n", std::to_string(job.ranks)};
    command.insert(command.end(), {own_executable(), "run", job.deck, "--out", folder.string()});
    for (const std::string& set : overrides) command.insert(command.end(), {"--set", set});
    if (job.max_steps) command.insert(command.end(), {"--max-steps", *job.max_steps});
    fs::create_directories(folder);
    fs::remove(folder / "sweep_case.txt");
    std::cout << "  " << name << " (" << described << "): running" << std::flush;
    result.exit_code = run_job(command, log);
    std::cout << (result.exit_code == 0 ? ", done\n"
                                        : ", failed with exit code " + std::to_string(result.exit_code) + " (see " + log + ")\n");
    std::ofstream(folder / "sweep_case.txt") << stamp << "exit " << result.exit_code << "\n";
  }
  if (result.exit_code == 0) result.metrics = read_metrics(folder / "metrics.csv");
  return result;
}

std::string number_text(double x) {
  char text[32];
  for (int digits = 6; digits <= 17; ++digits) {
    std::snprintf(text, sizeof text, "%.*g", digits, x);
    if (std::strtod(text, nullptr) == x) break;
  }
  return text;
}

}  // namespace hvi::sweep::detail
