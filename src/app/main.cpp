// hvi: the command line (docs/design.md "Command line"). Exit codes: 0 ok, 1 other failure, 2 bad input,
// 3 numerical failure, 4 stopped by a signal after a checkpoint, 5 an output file could not be
// written. Every rank takes the same decision, so no rank is left waiting.
#include <mpi.h>
#include <petscsys.h>

#include <cmath>
#include <csignal>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <iostream>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "hvi/analysis/fragments_command.hpp"
#include "hvi/core/error.hpp"
#include "hvi/core/log.hpp"
#include "hvi/analysis/radiograph.hpp"
#include "hvi/convert/convert_command.hpp"
#include "hvi/driver/material_driver.hpp"
#include "hvi/driver/run.hpp"
#include "hvi/io/h5file.hpp"
#include "hvi/sweep/sweep.hpp"

namespace {

constexpr const char* kUsage = R"(usage:
  hvi run DECK.toml [--out DIR] [--restart CHECKPOINT.h5] [--max-steps N] [--set PATH=VALUE ...]
          [PETSc options, e.g. -log_view]
  hvi check DECK.toml [--out DIR] [--set PATH=VALUE ...]
      --set replaces or adds one deck key before the deck is read, e.g. --set run.end_time=20e-6,
      --set 'body.projectile.velocity=[0, 0, -700]' (docs/deck.md "Changing a deck from the command line")
  hvi fragments INPUT [--method connectivity|dbscan] [--eps L] [--min-points K] [--dust N] [--csv FILE]
                [--bodies I,J]
  hvi material MATERIAL.toml --path uniaxial_stress|uniaxial_strain|shear --rate R --to STRAIN
               [--temperature T] [--steps N]
      drives one material point from strain 0 to STRAIN (negative: compression) in N steps
      (default 1000) at constant rate R (1/s), from the material's room temperature or T (K), and
      prints CSV: time,strain,von_mises,pressure,plastic_strain,temperature,damage (one row per
      step; strain is the logarithmic strain, or the shear strain gamma for --path shear)
  hvi convert MODEL.k --out DECK.toml [--units m-s-kg|mm-ms-kg|mm-s-t|mm-ms-g|cm-us-g]
      writes an LS-DYNA keyword deck as an hvi deck, each part's geometry in a file next to it
      (docs/convert.md); --units: the keyword file's unit system (default m-s-kg)
  hvi radiograph OUTPUT [--out DIR] [--beam x|y|z] [--size W,H] [--pixel M] [--center X,Y,Z]
                 [--mu I=M2_PER_KG,...] [--noise SIGMA] [--seed N] [--source-distance L] [--anode-spacing D]
                 [--detector-distance E]
      renders flash X-ray images (16-bit PNG) of a run's field outputs and FXRIP's sequence.json
      (docs/fxrip.md "hvi radiograph")
  hvi sweep DECK.toml --vary PATH=START:STOP:STEP|V1,V2,... [--vary ...] [--set PATH=VALUE ...] [--out DIR]
            [--ranks N] [--mpiexec MPIRUN] [--max-steps N]
      runs the deck once per combination of the varied keys (each case `hvi run --set ...` in
      DIR/case_NNN; a case finished before is kept) and tabulates their metrics in DIR/sweep.csv;
      a --vary NAME without a dot is a variable for {NAME} in --set values (docs/sweep.md)
  hvi v50 DECK.toml --low V --high V [--tolerance T] [--also V,V,...] --set 'PATH=...{speed}...' [--out DIR]
          [--ranks N] [--mpiexec MPIRUN] [--max-steps N]
      the ballistic limit by bisection on metrics.csv's perforated (to T m/s, default 10), and the
      Recht-Ipson fit v_r = a (v^p - v_bl^p)^(1/p) to the perforating shots: DIR/v50.csv, v50_fit.csv
  hvi --version | --help
Run in parallel with: mpirun -n N hvi run DECK.toml
Exit codes: 0 ok, 1 other failure, 2 bad input (deck, file, option), 3 numerical failure,
4 stopped by SIGTERM/SIGINT after a checkpoint (resume with --restart), 5 an output file could
not be written (disk full, folder not writable).)";

struct CommandLine {
  std::string command;
  hvi::driver::RunOptions run;
  hvi::driver::MaterialCommand material;
  hvi::analysis::FragmentsOptions fragments;
  hvi::convert::ConvertOptions convert;
  hvi::analysis::RadiographOptions radiograph;
  std::string radiograph_option;  // the first option only `hvi radiograph` takes, if any
  std::string material_option;    // the first option only `hvi material` takes, if any
  std::string fragments_option;   // the first option only `hvi fragments` takes, if any
  bool units_given = false;       // --units, which only `hvi convert` takes
  std::vector<char*> petsc_args;  // everything starting with a single '-': passed to PETSc
};

std::int64_t parse_count(const std::string& option, const std::string& value) {
  char* end = nullptr;
  const long long n = std::strtoll(value.c_str(), &end, 10);
  if (value.empty() || *end != '\0' || n < 0)
    throw hvi::InputError({"command line", 0, 0}, option, "expected a non-negative integer, got '" + value + "'");
  return n;
}

double parse_number(const std::string& option, const std::string& value) {
  char* end = nullptr;
  const double x = std::strtod(value.c_str(), &end);
  if (value.empty() || *end != '\0' || !std::isfinite(x))
    throw hvi::InputError({"command line", 0, 0}, option, "expected a number, got '" + value + "'");
  return x;
}

bool is_hvi_option(const std::string& arg) {
  for (const char* option : {"--help", "--version", "--out", "--restart", "--set", "--max-steps", "--path", "--rate", "--to",
                             "--temperature", "--steps", "--units"})
    if (arg == option) return true;
  return hvi::analysis::is_fragments_option(arg) || hvi::analysis::is_radiograph_option(arg);
}

CommandLine parse_command_line(int argc, char** argv) {
  CommandLine cl;
  cl.petsc_args.push_back(argv[0]);
  std::vector<std::string> positional;
  for (int i = 1; i < argc; ++i) {
    const std::string arg = argv[i];
    auto value = [&]() -> std::string {
      if (i + 1 >= argc) throw hvi::InputError({"command line", 0, 0}, arg, "needs a value");
      return argv[++i];
    };
    if (arg == "--help" || arg == "-h") {
      cl.command = "help";
    } else if (arg == "--version") {
      cl.command = "version";
    } else if (arg == "--out") {
      cl.run.out_dir = value();
    } else if (arg == "--restart") {
      cl.run.restart = value();
    } else if (arg == "--set") {
      cl.run.overrides.push_back(value());
    } else if (arg == "--units") {
      cl.convert.units = value();
      cl.units_given = true;
    } else if (arg == "--max-steps") {
      cl.run.max_steps = parse_count(arg, value());
    } else if (arg == "--path" || arg == "--rate" || arg == "--to" || arg == "--temperature" || arg == "--steps") {
      if (cl.material_option.empty()) cl.material_option = arg;
      if (arg == "--path") cl.material.path = value();
      if (arg == "--rate") cl.material.rate = parse_number(arg, value());
      if (arg == "--to") cl.material.to = parse_number(arg, value());
      if (arg == "--temperature") cl.material.temperature = parse_number(arg, value());
      if (arg == "--steps") cl.material.steps = parse_count(arg, value());
    } else if (hvi::analysis::is_radiograph_option(arg)) {
      if (cl.radiograph_option.empty()) cl.radiograph_option = arg;
      hvi::analysis::set_radiograph_option(cl.radiograph, arg, value());
    } else if (hvi::analysis::is_fragments_option(arg)) {
      if (cl.fragments_option.empty()) cl.fragments_option = arg;
      hvi::analysis::set_fragments_option(cl.fragments, arg, value());
    } else if (arg.rfind("--", 0) == 0) {
      throw hvi::InputError({"command line", 0, 0}, arg, "unknown option (see hvi --help)");
    } else if (arg.size() > 1 && arg[0] == '-') {
      // hvi's own options have two dashes; one dash would hand them to PETSc, which ignores what
      // it does not know, and the whole run would start without them.
      if (const std::string own = "-" + arg; is_hvi_option(own))
        throw hvi::InputError({"command line", 0, 0}, arg, "unknown option; did you mean " + own + "?");
      cl.petsc_args.push_back(argv[i]);
      // A PETSc option's value, when the next word is not an option itself.
      if (i + 1 < argc && argv[i + 1][0] != '-') cl.petsc_args.push_back(argv[++i]);
    } else {
      positional.push_back(arg);
    }
  }
  if (!cl.command.empty()) return cl;
  if (positional.empty()) throw hvi::InputError({"command line", 0, 0}, "", "no command given\n" + std::string(kUsage));
  cl.command = positional[0];
  if (cl.command != "run" && cl.command != "check" && cl.command != "fragments" && cl.command != "material" &&
      cl.command != "convert" && cl.command != "radiograph")
    throw hvi::InputError({"command line", 0, 0}, cl.command, "unknown command (see hvi --help)");
  if (positional.size() != 2)
    throw hvi::InputError({"command line", 0, 0}, cl.command, "expects exactly one input file");
  cl.run.deck = positional[1];
  cl.material.file = positional[1];
  cl.fragments.input = positional[1];
  cl.convert.input = positional[1];
  cl.radiograph.input = positional[1];
  cl.radiograph.out = cl.run.out_dir.value_or("");
  if (cl.command != "radiograph" && !cl.radiograph_option.empty())
    throw hvi::InputError({"command line", 0, 0}, cl.radiograph_option, "only applies to hvi radiograph");
  if (cl.command == "radiograph" && (cl.run.restart || cl.run.max_steps || !cl.material_option.empty() ||
                                     !cl.fragments_option.empty() || cl.units_given)) {
    const std::string option = cl.run.restart     ? "--restart"
                               : cl.run.max_steps ? "--max-steps"
                               : cl.units_given   ? "--units"
                                                  : (cl.material_option.empty() ? cl.fragments_option : cl.material_option);
    throw hvi::InputError({"command line", 0, 0}, option, "does not apply to hvi radiograph");
  }
  cl.convert.out = cl.run.out_dir.value_or("");
  if (cl.command != "convert" && cl.units_given)
    throw hvi::InputError({"command line", 0, 0}, "--units", "only applies to hvi convert");
  if (cl.command == "convert" && (cl.run.restart || cl.run.max_steps || !cl.material_option.empty() ||
                                  !cl.fragments_option.empty())) {
    const std::string option = cl.run.restart     ? "--restart"
                               : cl.run.max_steps ? "--max-steps"
                                                  : (cl.material_option.empty() ? cl.fragments_option : cl.material_option);
    throw hvi::InputError({"command line", 0, 0}, option, "does not apply to hvi convert");
  }
  if (cl.command != "fragments" && !cl.fragments_option.empty())
    throw hvi::InputError({"command line", 0, 0}, cl.fragments_option, "only applies to hvi fragments");
  if (cl.command == "fragments" && (cl.run.out_dir || cl.run.restart || cl.run.max_steps || !cl.material_option.empty())) {
    const char* option = cl.run.out_dir ? "--out" : cl.run.restart ? "--restart" : cl.run.max_steps ? "--max-steps" : cl.material_option.c_str();
    throw hvi::InputError({"command line", 0, 0}, option, "does not apply to hvi fragments");
  }
  if (cl.command != "material" && !cl.material_option.empty())
    throw hvi::InputError({"command line", 0, 0}, cl.material_option, "only applies to hvi material");
  if (cl.command == "material" && (cl.run.out_dir || cl.run.restart || cl.run.max_steps)) {
    const char* option = cl.run.out_dir ? "--out" : cl.run.restart ? "--restart" : "--max-steps";
    throw hvi::InputError({"command line", 0, 0}, option, "does not apply to hvi material");
  }
  if (!cl.run.overrides.empty() && cl.command != "run" && cl.command != "check")
    throw hvi::InputError({"command line", 0, 0}, "--set", "only applies to hvi run and hvi check");
  if (cl.command == "check" && cl.run.restart)
    throw hvi::InputError({"command line", 0, 0}, "--restart", "only applies to hvi run");
  return cl;
}

int execute(const CommandLine& cl, MPI_Comm comm) {
  if (cl.command == "help") {
    hvi::log_info(kUsage);
    return hvi::kExitOk;
  }
  if (cl.command == "version") {
    hvi::log_info(std::string("hvi ") + HVI_VERSION);
    return hvi::kExitOk;
  }
  if (cl.command == "fragments") return hvi::analysis::run_fragments_command(cl.fragments, comm);
  if (cl.command == "convert") return hvi::convert::run_convert_command(cl.convert, comm);
  if (cl.command == "radiograph") return hvi::analysis::run_radiograph_command(cl.radiograph, comm);
  if (cl.command == "material")
    hvi::driver::run_material(cl.material, comm);
  else if (cl.command == "check")
    hvi::driver::check(cl.run, comm);
  else
    return hvi::driver::run(cl.run, comm);
  return hvi::kExitOk;
}

// A single-dash option that neither hvi nor PETSc took (a typo such as -log_veiw) is said at the end,
// as PETSc's -options_left would.
void report_unused_petsc_options() {
  PetscInt count = 0;
  char** names = nullptr;
  char** values = nullptr;
  if (PetscOptionsLeftGet(nullptr, &count, &names, &values) != 0) return;
  for (PetscInt k = 0; k < count; ++k)
    hvi::log_info(std::string("warning: option -") + names[k] + (values[k] ? std::string(" ") + values[k] : "") +
                  " was not used (neither an hvi option nor one PETSc knows; see hvi --help)");
  PetscOptionsLeftRestore(nullptr, &count, &names, &values);
}

}  // namespace

int main(int argc, char** argv) {
  // hvi sweep and hvi v50 start each case as a job of its own, so they run without MPI themselves.
  if (argc > 1 && std::string_view(argv[1]) == "sweep") return hvi::sweep::run_sweep_command(argc, argv);
  if (argc > 1 && std::string_view(argv[1]) == "v50") return hvi::sweep::run_v50_command(argc, argv);
  MPI_Init(&argc, &argv);
  hvi::Log::instance().set_comm(MPI_COMM_WORLD);
  int code = hvi::kExitOk;
  CommandLine cl;
  try {
    cl = parse_command_line(argc, argv);
  } catch (const hvi::InputError& error) {
    hvi::log_error(error.what());
    MPI_Finalize();
    return hvi::kExitBadInput;
  }
  int petsc_argc = static_cast<int>(cl.petsc_args.size());
  cl.petsc_args.push_back(nullptr);
  char** petsc_argv = cl.petsc_args.data();
  // PETSc's own signal handler would take SIGTERM from the run's (driver/run.cpp), and PetscFinalize
  // resets SIGTERM to its default action: a rank still in PetscFinalize when mpirun sends SIGTERM
  // (once another rank has exited with 4) died of it, and mpirun reported 143 instead of 4 (about 1
  // run in 8 of tests/integration/signal_stop.sh on 2 ranks). Without it, SIGTERM stays a stop
  // request until the process exits; a crash still ends the job, as mpirun stops every rank.
  PetscOptionsSetValue(nullptr, "-no_signal_handler", nullptr);
  if (PetscInitialize(&petsc_argc, &petsc_argv, nullptr, nullptr) != 0) {
    MPI_Finalize();
    return hvi::kExitOther;
  }
  try {
    code = execute(cl, PETSC_COMM_WORLD);
  } catch (const hvi::InputError& error) {
    hvi::log_error(error.what());
    code = hvi::kExitBadInput;
  } catch (const hvi::NumericalError& error) {
    hvi::log_error("stopped: numerical failure");
    code = hvi::kExitNumerical;
  } catch (const hvi::WriteError& error) {
    // Agreed on every rank (io and driver check each write): nothing more can be written there.
    hvi::log_error(std::string("error: ") + error.what());
    hvi::log_error("stopped: an output file could not be written; free space (or choose another --out) and "
                   "restart from the last checkpoint");
    code = hvi::kExitWriteFailed;
    if (hvi::io::hdf5_write_failed()) MPI_Abort(MPI_COMM_WORLD, code);  // see io/h5file.hpp
  } catch (const std::exception& error) {
    // Not necessarily collective: the other ranks may be waiting in a collective call this rank
    // will never make, so stop them all now. What was last checkpointed stays restorable.
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    hvi::Log::instance().error_from_this_rank("hvi: error on rank " + std::to_string(rank) + ": " + error.what() +
                                              " (stopping every rank; restart from the last checkpoint)");
    MPI_Abort(MPI_COMM_WORLD, hvi::kExitOther);
  }
  report_unused_petsc_options();
  hvi::Log::instance().close_file();
  PetscFinalize();
  // The outcome is decided. mpirun sends SIGTERM to the ranks still finishing once one has exited
  // with a non-zero code: it must not kill them (mpirun would report 143 instead of the code every
  // rank agreed on).
  std::signal(SIGTERM, SIG_IGN);
  std::signal(SIGINT, SIG_IGN);
  // Nothing may be left in a buffer once MPI_Finalize returns: a launcher without a grace period
  // (Open MPI's odls_base_sigkill_timeout 0) kills a rank then as soon as another has exited.
  std::cout.flush();
  std::fflush(nullptr);
  MPI_Finalize();
  return code;
}
