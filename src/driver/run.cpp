#include "hvi/driver/run.hpp"

#include <algorithm>
#include <cmath>
#include <csignal>
#include <cstdio>
#include <filesystem>
#include <map>
#include <optional>

#include "hvi/analysis/fragment_files.hpp"
#include "hvi/core/error.hpp"
#include "hvi/core/log.hpp"
#include "hvi/core/timers.hpp"
#include "hvi/deck/parser.hpp"
#include "hvi/deck/restart_changes.hpp"
#include "hvi/driver/closing_report.hpp"
#include "hvi/driver/fault_injection.hpp"
#include "hvi/driver/fragment_detection.hpp"
#include "hvi/driver/impact_metrics_output.hpp"
#include "hvi/driver/model_size.hpp"
#include "hvi/driver/progress.hpp"
#include "hvi/driver/schedule.hpp"
#include "hvi/driver/setup_checks.hpp"
#include "hvi/driver/simulation.hpp"
#include "hvi/driver/summary.hpp"
#include "hvi/io/checkpoint.hpp"
#include "hvi/io/history.hpp"
#include "hvi/io/mesh_output.hpp"
#include "hvi/io/particle_output.hpp"
#include "hvi/parallel/collective_file.hpp"

namespace hvi::driver {

namespace {

namespace fs = std::filesystem;

// The stop a signal asks for (its number; 0: none). The handler only records it: the time loop
// agrees on it over all ranks at the start of a step, where a checkpoint can be written.
volatile std::sig_atomic_t stop_signal = 0;
extern "C" void request_stop(int signal) { stop_signal = signal; }

// From the start of a run, SIGTERM and SIGINT ask for a stop, until the process exits: a rank that
// has finished must not die of the SIGTERM mpirun sends the others once the first rank has exited
// with a non-zero code (mpirun would then report 143 instead of the ranks' 4).
void stop_on_signals() {
  std::signal(SIGTERM, request_stop);
  std::signal(SIGINT, request_stop);
}

// What the ranks agree on at the start of a step, in one collective: the signal some rank
// received (the largest number), and whether rank 0's wall clock says a checkpoint is due (one
// clock decides, so that the ranks cannot disagree).
struct StepRequests {
  int signal = 0;
  bool checkpoint = false;
};
StepRequests agreed_step_requests(MPI_Comm comm, bool checkpoint_due_here) {
  int local[2] = {stop_signal, checkpoint_due_here ? 1 : 0}, global[2] = {0, 0};
  MPI_Allreduce(local, global, 2, MPI_INT, MPI_MAX, comm);
  return {global[0], global[1] != 0};
}

// Rank 0's wall clock since the last checkpoint (or the start), against [checkpoint] wall_interval.
class WallCheckpointClock {
 public:
  WallCheckpointClock(double interval, MPI_Comm comm) : interval_(interval) {
    int rank = 0;
    MPI_Comm_rank(comm, &rank);
    decides_ = rank == 0 && interval > 0.0;
    restart();
  }
  bool due() const { return decides_ && MPI_Wtime() - since_ >= interval_; }
  void restart() { since_ = MPI_Wtime(); }

 private:
  double interval_;
  bool decides_ = false;
  double since_ = 0.0;
};

deck::FileReader collective_reader(MPI_Comm comm) {
  return [comm](const std::string& path) { return parallel::read_file_on_root(path, comm); };
}

// Creates the output folder on rank 0; a failure is bad input on every rank.
void make_output_dir(const std::string& dir, MPI_Comm comm) {
  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string problem;
  if (rank == 0) {
    std::error_code error;
    fs::create_directories(dir, error);
    if (error || !fs::is_directory(dir)) problem = "cannot create output folder " + dir + ": " + error.message();
  }
  int length = static_cast<int>(problem.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length == 0) return;
  problem.resize(length);
  MPI_Bcast(problem.data(), length, MPI_CHAR, 0, comm);
  throw InputError(problem);
}

bool has_fem_bodies(const deck::Model& model) {
  return std::any_of(model.bodies.begin(), model.bodies.end(),
                     [](const deck::Body& b) { return b.method == deck::Method::Fem; });
}

bool has_ties(const deck::Model& model) {
  return std::any_of(model.contacts.begin(), model.contacts.end(),
                     [](const deck::ContactPair& p) { return p.kind == deck::ContactKind::Tied; });
}
// The names of a tied pair's SPH body and FE body.
std::string sph_side(const deck::Model& model, const deck::ContactPair& pair) {
  return model.bodies[model.bodies[pair.first].method == deck::Method::Sph ? pair.first : pair.second].name;
}
std::string fem_side(const deck::Model& model, const deck::ContactPair& pair) {
  return model.bodies[model.bodies[pair.first].method == deck::Method::Fem ? pair.first : pair.second].name;
}

std::vector<std::string> history_columns(const deck::Model& model) {
  std::vector<std::string> columns{"time",           "step",         "dt",         "kinetic_energy",
                                   "internal_energy", "contact_energy", "total_energy", "momentum_x",
                                   "momentum_y",     "momentum_z",   "external_work", "energy_error",
                                   "mass"};
  if (has_fem_bodies(model))
    for (const char* name : {"hourglass_energy", "eroded_mass", "eroded_energy"}) columns.push_back(name);
  for (std::size_t w = 0; w < model.walls.size(); ++w) columns.push_back("wall_force_" + std::to_string(w));
  for (const deck::Body& body : model.bodies) {
    columns.push_back("contact_force_" + body.name);
    for (const char* axis : {"_x", "_y", "_z"}) columns.push_back("velocity_" + body.name + axis);
  }
  // Per penalty pair (segment and particle contact): |force on the first body from the second|; a
  // self-contact pair (first = second): the sum of its hits' force magnitudes.
  for (const deck::ContactPair& pair : model.contacts)
    if (pair.kind == deck::ContactKind::Penalty)
      columns.push_back("contact_force_" + model.bodies[pair.first].name + "_" + model.bodies[pair.second].name);
  // Energies per body (LS-DYNA's matsum): kinetic, internal, and for FE bodies the hourglass energy.
  for (const deck::Body& body : model.bodies) {
    columns.push_back("kinetic_energy_" + body.name);
    columns.push_back("internal_energy_" + body.name);
    if (body.method == deck::Method::Fem) columns.push_back("hourglass_energy_" + body.name);
  }
  // Last, so that the columns before them keep their places: angular momentum about the origin;
  // with ties, the work their forces did on the FE nodes and per tied pair |force on the FE body|.
  for (const char* axis : {"_x", "_y", "_z"}) columns.push_back(std::string("angular_momentum") + axis);
  if (has_ties(model)) {
    columns.push_back("tie_work");
    for (const deck::ContactPair& pair : model.contacts)
      if (pair.kind == deck::ContactKind::Tied)
        columns.push_back("tie_force_" + sph_side(model, pair) + "_" + fem_side(model, pair));
  }
  return columns;
}

std::vector<double> history_row(const Simulation& sim) {
  const Totals& t = sim.totals();
  std::vector<double> row{sim.clock().time, static_cast<double>(sim.clock().step), sim.clock().dt,
                          t.kinetic,         t.internal,   t.contact,  t.total,   t.momentum[0],
                          t.momentum[1],     t.momentum[2], t.external_work, t.energy_error, t.mass};
  if (has_fem_bodies(sim.model())) row.insert(row.end(), {t.hourglass, t.eroded_mass, t.eroded_energy});
  row.insert(row.end(), t.wall_force.begin(), t.wall_force.end());
  for (const BodyTotals& body : sim.body_totals()) {
    const auto& f = body.contact_force;
    row.push_back(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
    row.insert(row.end(), body.velocity.begin(), body.velocity.end());
  }
  for (const auto& f : t.pair_force) row.push_back(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
  const std::vector<deck::Body>& bodies = sim.model().bodies;
  for (std::size_t b = 0; b < bodies.size(); ++b) {
    row.push_back(t.body_kinetic[b]);
    row.push_back(t.body_internal[b]);
    if (bodies[b].method == deck::Method::Fem) row.push_back(t.body_hourglass[b]);
  }
  row.insert(row.end(), t.angular_momentum.begin(), t.angular_momentum.end());
  if (has_ties(sim.model())) {
    row.push_back(t.tie_work);
    for (const auto& f : t.tie_force) row.push_back(std::sqrt(f[0] * f[0] + f[1] * f[1] + f[2] * f[2]));
  }
  return row;
}

std::vector<std::string> extra_fields(const deck::Model& model) {
  std::vector<std::string> extras;
  for (const std::string& f : model.output.fields)
    if (io::is_extra_particle_field(f)) extras.push_back(f);
  // Fragments are shown where they are and where they came from (thesis Fig. 6.22).
  if (model.fragments) {
    extras.push_back("fragment");
    if (std::find(extras.begin(), extras.end(), "initial_position") == extras.end()) extras.push_back("initial_position");
  }
  return extras;
}

std::string output_name(int index) {
  char name[32];
  std::snprintf(name, sizeof name, "output_%06d.h5", index);
  return name;
}

class Outputs {
 public:
  Outputs(const deck::Model& model, Schedule& schedule, MPI_Comm comm)
      : model_(model), schedule_(schedule), comm_(comm), dir_(model.output.dir), extras_(extra_fields(model)) {
    MPI_Comm_rank(comm_, &rank_);
  }

  // emergency: the state a numerical failure stopped at, which may hold NaN, with its velocities
  // v^{n-1/2}; no fragment analysis runs on it (the fragment column is -1).
  void write_fields(const Simulation& sim, bool emergency = false) {
    ScopedPhase phase(Phase::Output);
    const std::string file_name = output_name(schedule_.output_index);
    std::vector<std::int64_t> fragment;
    if (model_.fragments)
      fragment = emergency ? std::vector<std::int64_t>(sim.particles().n_owned, -1) : write_fragment_table(sim);
    {
      io::H5File file = io::H5File::create((fs::path(dir_) / file_name).string(), comm_);
      file.write_attribute("/", "time", sim.clock().time);
      file.write_attribute("/", "step", sim.clock().step);
      int size = 1;
      MPI_Comm_size(comm_, &size);
      file.write_attribute("/", "ranks", size);
      file.write_attribute("/", "hvi_version", std::string(HVI_VERSION));
      // The emergency output has the state's v^{n-1/2}: the failure may have come before the
      // step's kick gave v^n.
      const sph::ParticleSet& p = sim.particles();
      io::write_particles(file, p,
                          emergency ? p.f64(p.col.velocity).first(3 * p.n_owned)
                                    : std::span<const double>(sim.velocity_at_step()),
                          extras_, rank_, fragment);
      if (const FemDomain* fem = sim.fem()) {
        const fem::NodeSet& nodes = fem->nodes();
        io::write_mesh(file, {&nodes, &fem->elements(),
                              emergency ? nodes.f64(nodes.col.velocity).first(3 * nodes.n_owned)
                                        : std::span<const double>(fem->velocity_at_step()),
                              fem->node_file_rows(), rank_});
      }
      file.close();
    }
    const FemDomain* fem = sim.fem();
    schedule_.outputs.push_back({sim.clock().time, file_name, sim.global_particle_count(),
                                 fem ? fem->global_nodes() : 0, fem ? fem->global_elements() : 0});
    schedule_.output_index += 1;
    write_on_root(comm_, [&] {
      std::vector<io::XdmfStep> steps;
      for (const OutputRecord& r : schedule_.outputs)
        steps.push_back(
            {r.time, r.file, {io::particle_grid(r.particles, extras_), io::mesh_grid(r.nodes, r.elements)}});
      io::write_xdmf((fs::path(dir_) / "output.xdmf").string(), steps);
    });
  }

  // An emergency checkpoint (of a failing state) deletes no older one: the newest of those is the
  // last good state to restart from.
  void write_checkpoint(const Simulation& sim, const std::string& digest, bool emergency = false) {
    ScopedPhase phase(Phase::Checkpoint);
    char name[48];
    std::snprintf(name, sizeof name, "checkpoint_%09lld.h5", static_cast<long long>(sim.clock().step));
    // A failure in the step a good checkpoint was just written at must not overwrite it.
    if (emergency && !schedule_.checkpoints.empty() && schedule_.checkpoints.back() == name)
      std::snprintf(name, sizeof name, "checkpoint_%09lld_failed.h5", static_cast<long long>(sim.clock().step));
    const std::string path = (fs::path(dir_) / name).string();
    io::CheckpointMeta meta;
    meta.time = sim.clock().time;
    meta.step = sim.clock().step;
    meta.dt_prev = sim.clock().dt_prev;
    meta.dt = sim.clock().dt;
    meta.external_work = sim.ledger().external_work;
    meta.initial_total_energy = sim.ledger().initial_total;
    meta.energy_scale = sim.ledger().scale;
    meta.hourglass_energy = sim.ledger().hourglass_energy;
    meta.body_hourglass_energy = sim.ledger().body_hourglass;
    meta.contact_work = sim.ledger().contact_work;
    meta.contact_time_step = sim.ledger().contact_time_step;
    meta.tie_work = sim.ledger().tie_work;
    meta.ties_released = sim.ties_released();
    meta.digest = digest;
    meta.sources = sim.model().sources;
    meta.schedule = schedule_.encode();
    std::vector<io::CheckpointTable> tables{{"state", &sim.particles().table, sim.particles().n_owned}};
    FieldTable elements;  // connectivity as global node ids
    if (const FemDomain* fem = sim.fem()) {
      elements = fem->elements_for_checkpoint();
      tables.push_back({"mesh_nodes", &fem->nodes().table, fem->nodes().n_owned});
      tables.push_back({"mesh_elements", &elements, fem->elements().n_owned});
    }
    io::write_checkpoint(path, comm_, tables, meta);
    log_info("checkpoint " + path);
    if (emergency) {
      log_error(schedule_.checkpoints.empty()
                    ? std::string("no checkpoint of a good state was written before it: start again from the deck")
                    : "the last good state is in " + (fs::path(dir_) / schedule_.checkpoints.back()).string() +
                          " (restart from it with --restart, e.g. with a smaller [run] cfl)");
    }
    schedule_.checkpoints.push_back(name);
    // Keep only the newest `keep`.
    while (!emergency && static_cast<int>(schedule_.checkpoints.size()) > model_.checkpoint.keep) {
      if (rank_ == 0) {
        std::error_code ignored;
        fs::remove(fs::path(dir_) / schedule_.checkpoints.front(), ignored);
      }
      schedule_.checkpoints.erase(schedule_.checkpoints.begin());
    }
  }

 private:
  // Finds the fragments, writes their table next to the field output and returns the fragment id
  // of each owned particle.
  std::vector<std::int64_t> write_fragment_table(const Simulation& sim) {
    ScopedPhase phase(Phase::Fragments);
    const DetectedFragments found = detect_fragments(sim, *model_.fragments, model_.fragments->bodies);
    const std::string path = (fs::path(dir_) / fragment_table_name(schedule_.output_index)).string();
    write_on_root(comm_, [&] { analysis::write_fragment_table(path, found.result.table); });
    return found.result.fragment;
  }

  const deck::Model& model_;
  Schedule& schedule_;
  MPI_Comm comm_;
  int rank_ = 0;
  std::string dir_;
  std::vector<std::string> extras_;
};

std::string format_seconds(double s) {
  char text[32];
  std::snprintf(text, sizeof text, "%.3g s", s);
  return text;
}

// The checkpoint's header, with errors that name the --restart option and its file.
io::CheckpointMeta read_restart_meta(const std::string& path, MPI_Comm comm) {
  if (!parallel::file_exists_on_root(path, comm)) throw InputError({path, 0, 0}, "--restart", "no such file");
  try {
    return io::read_checkpoint_meta(path, comm);
  } catch (const InputError& error) {
    throw InputError({path, 0, 0}, "--restart", "not an hvi checkpoint (" + error.message() + ")");
  }
}

}  // namespace

deck::Model load_model(const RunOptions& options, MPI_Comm comm) {
  deck::ParseOptions parse;
  parse.include_dirs = deck::default_include_dirs();
  parse.output_dir = options.out_dir;
  parse.overrides = options.overrides;
  deck::Model now = deck::parse_deck(options.deck, collective_reader(comm), parse);
  if (options.max_steps) now.run.max_steps = options.max_steps;
  if (!options.restart) return now;

  // The model from the checkpoint; the run control from the deck given now.
  const io::CheckpointMeta meta = read_restart_meta(*options.restart, comm);
  if (meta.sources.empty()) throw InputError(*options.restart + ": the checkpoint holds no deck");
  std::map<std::string, std::string> stored(meta.sources.begin(), meta.sources.end());
  const deck::FileReader from_checkpoint = [stored](const std::string& path) -> std::optional<std::string> {
    const auto it = stored.find(path);
    if (it == stored.end()) return std::nullopt;
    return it->second;
  };
  // Include files resolve exactly as when the checkpointed run started (same search folders); the
  // texts come from the checkpoint, so later edits of those files do not change the model. So do
  // that run's --set options (refuse_physics_changes refuses a restart whose --set differ).
  parse.overrides = deck::overrides_of(meta.sources);
  deck::Model model = deck::parse_deck(meta.sources.front().first, from_checkpoint, parse);
  model.run = now.run;
  model.output = now.output;
  model.checkpoint = now.checkpoint;
  // The analyses do not change the physics: the deck given now decides them too.
  model.fragments = now.fragments;
  model.metrics = now.metrics;
  if (deck::source_digest(now) != meta.digest) {
    deck::refuse_physics_changes(model, now, *options.restart);
    log_info("note: " + options.deck + " differs from the deck stored in " + *options.restart +
             " in how the run is controlled only; its [run], [output], [checkpoint], [fragments] and [metrics] "
             "are used, the model comes from the checkpoint");
  }
  return model;
}

void check(const RunOptions& options, MPI_Comm comm) {
  const deck::Model model = load_model(options, comm);
  const ModelSize size = estimate_model_size(model);
  refuse_models_that_cannot_fit(model, size, comm);
  Simulation sim(model, comm);
  // The first force pass, as the run's: the contact finds the bodies' initial penetration.
  sim.compute_forces();
  const SetupReport report = inspect_setup(sim);
  print_model_summary(model, sim);
  int ranks = 1;
  MPI_Comm_size(comm, &ranks);
  log_info(describe_model_size(size, ranks));
  for (const std::string& line : describe_setup(model, report)) log_info(line);
  for (const std::string& line : unit_warnings(model, report)) log_info(line);
  enforce_setup(model, report);
}

int run(const RunOptions& options, MPI_Comm comm) {
  stop_on_signals();
  const std::optional<InjectedFault> fault = injected_fault_from_environment();
  const deck::Model model = load_model(options, comm);
  const ModelSize model_size = estimate_model_size(model);
  refuse_models_that_cannot_fit(model, model_size, comm);
  int rank = 0, size = 1;
  MPI_Comm_rank(comm, &rank);
  MPI_Comm_size(comm, &size);
  // Everything that can still be bad input (particle generation, the checkpoint's rows) is done
  // before the output folder is touched.
  Simulation sim(model, comm, options.restart ? &*options.restart : nullptr);
  // A new run's first force pass comes before the output folder: the set-up checks need the
  // penetrations its contact finds. A numerical failure in it still gets its folder and its
  // emergency files (below).
  std::optional<NumericalError> first_pass_failure;
  std::vector<std::string> setup_lines;
  if (!options.restart) {
    try {
      sim.compute_forces();
    } catch (const NumericalError& failure) {
      first_pass_failure = failure;
    }
    if (!first_pass_failure) {
      const SetupReport report = inspect_setup(sim);
      enforce_setup(model, report);
      setup_lines = describe_setup(model, report);
      for (const std::string& line : unit_warnings(model, report)) setup_lines.push_back(line);
    }
  }
  bool forces_ready = !options.restart;
  make_output_dir(model.output.dir, comm);
  Log::instance().open_file((fs::path(model.output.dir) / "run.log").string(), options.restart.has_value());
  const std::string digest = deck::source_digest(model);
  Schedule schedule;
  if (options.restart) {
    schedule = Schedule::decode(read_restart_meta(*options.restart, comm).schedule);
    schedule.resume_at(sim.clock().time, model.output, model.checkpoint);
  }
  Outputs outputs(model, schedule, comm);
  const std::string history_path = (fs::path(model.output.dir) / "history.csv").string();
  io::HistoryWriter history(history_path, history_columns(model), comm,
                            options.restart ? sim.clock().step : -1);

  log_info("hvi " + std::string(HVI_VERSION) + ": " + (model.title.empty() ? options.deck : model.title));
  // A new run opens with what hvi check prints (the model summary); a restart names its pairs.
  if (options.restart) {
    for (const deck::ContactPair& pair : model.contacts) log_info(describe_contact(model, pair));
  } else {
    print_model_summary(model, sim);
    log_info(describe_model_size(model_size, size));
  }
  const std::string mesh = sim.fem() ? ", " + std::to_string(sim.fem()->global_elements()) + " elements and " +
                                           std::to_string(sim.fem()->global_nodes()) + " nodes"
                                     : std::string();
  log_info(std::to_string(sim.global_particle_count()) + " particles" + mesh + " on " + std::to_string(size) +
           (size == 1 ? " rank" : " ranks") + ", end time " + format_seconds(model.run.end_time) + ", output in " +
           model.output.dir + (options.restart ? ", restarted from " + *options.restart : ""));
  for (const std::string& line : setup_lines) log_info(line);

  Progress progress(model, sim.clock());
  const std::int64_t first_step = sim.clock().step;
  double first_dt = 0.0;  // the run's (or restart's) first decided step
  bool inversion_reported = false;
  std::int64_t released_reported = 0;
  const auto finished = [&]() {
    const Clock& c = sim.clock();
    return c.time >= model.run.end_time * (1.0 - 1e-12) || (model.run.max_steps && c.step >= *model.run.max_steps);
  };
  WallCheckpointClock wall_checkpoint(model.checkpoint.wall_interval, comm);
  try {
    if (first_pass_failure) throw *first_pass_failure;
    while (true) {
      const bool last = finished();
      const Clock& clock = sim.clock();
      const StepRequests requests = agreed_step_requests(comm, wall_checkpoint.due());
      if (const int signal = requests.signal; signal != 0 && !last) {
        log_info(std::string("stopping on ") + (signal == SIGTERM ? "SIGTERM" : signal == SIGINT ? "SIGINT" : "a signal") +
                 " at step " + std::to_string(clock.step) + ", t " + format_seconds(clock.time) +
                 ": a checkpoint to resume from follows (hvi run DECK --restart CHECKPOINT)");
        outputs.write_checkpoint(sim, digest);
        return kExitStopped;
      }
      if (clock.step > first_step && (last || schedule.checkpoint_due(clock.time, model.checkpoint) ||
                                      requests.checkpoint)) {
        outputs.write_checkpoint(sim, digest);
        wall_checkpoint.restart();
      }
      if (fault) inject_fault(*fault, sim, rank);
      if (!forces_ready) sim.compute_forces();  // decides dt^{n+1/2}
      forces_ready = false;
      if (clock.step == first_step) first_dt = clock.dt;
      if (model.run.dt_min > 0.0 && clock.dt < model.run.dt_min && !last)
        throw NumericalError("time step " + format_seconds(clock.dt) + " fell below dt_min = " +
                             format_seconds(model.run.dt_min) + " at step " + std::to_string(clock.step));
      if (model.run.dt_min_ratio > 0.0 && clock.dt < model.run.dt_min_ratio * first_dt && !last)
        throw NumericalError("time step " + format_seconds(clock.dt) + " fell below dt_min_ratio = " +
                             std::to_string(model.run.dt_min_ratio) + " times the first step " +
                             format_seconds(first_dt) + " at step " + std::to_string(clock.step));
      sim.kick(last);
      // Inversion is not physics: it says the mesh cannot follow the deformation, and the mass of
      // what it erodes leaves the fight. Said once, when it first happens (the totals are global,
      // so every rank agrees on when).
      if (!inversion_reported && sim.totals().eroded_elements.by_reason[0] > 0) {
        inversion_reported = true;
        const std::int64_t n = sim.totals().eroded_elements.by_reason[0];
        log_info("warning: at step " + std::to_string(clock.step) + ", t " + format_seconds(clock.time) + ", " +
                 std::to_string(n) + (n == 1 ? " element" : " elements") +
                 " inverted (a volume or Gauss-point Jacobian not positive) and eroded: the mesh cannot "
                 "follow the deformation there (B-bar elements invert at a Gauss point first); eroded_mass "
                 "in history.csv counts their mass");
      }
      // A tied particle whose face's element eroded moves on its own from then on: said when it
      // first happens, then each time the count has doubled, and in the closing report.
      if (sim.totals().ties_released >= std::max<std::int64_t>(1, 2 * released_reported)) {
        released_reported = sim.totals().ties_released;
        log_info("at step " + std::to_string(clock.step) + ", t " + format_seconds(clock.time) + ": " +
                 std::to_string(released_reported) + (released_reported == 1 ? " tied particle" : " tied particles") +
                 " released so far (the element of its face eroded: it moves on its own from then on)");
      }
      if (model.run.energy_error_limit > 0.0 && std::abs(sim.totals().energy_error) > model.run.energy_error_limit)
        throw NumericalError("the relative energy error " + std::to_string(sim.totals().energy_error) +
                             " passed energy_error_limit = " + std::to_string(model.run.energy_error_limit) +
                             " at step " + std::to_string(clock.step));
      // The books balance even when the penalty contact turns unstable and throws nodes out: its
      // work then shows as a negative contact energy, which no stable contact can reach.
      if (model.run.energy_error_limit > 0.0 &&
          -sim.totals().contact > model.run.energy_error_limit * sim.ledger().scale)
        throw NumericalError("the penalty contact has given the bodies " + std::to_string(-sim.totals().contact) +
                             " J (contact_energy), more than energy_error_limit = " +
                             std::to_string(model.run.energy_error_limit) + " of the energy scale " +
                             std::to_string(sim.ledger().scale) + " J, at step " + std::to_string(clock.step));
      if (last || clock.step == first_step || schedule.history_due(clock.time, model.output)) history.append(history_row(sim));
      if (last || clock.step == first_step || schedule.output_due(clock.time, model.output)) outputs.write_fields(sim);
      progress.report(sim.clock(), sim.totals(), last);
      if (last) break;
      sim.drift();
    }
  } catch (const NumericalError& failure) {
    log_error("error: " + std::string(failure.what()));
    log_error("writing an emergency checkpoint of the state at step " + std::to_string(sim.clock().step));
    outputs.write_checkpoint(sim, digest, true);
    log_error("and a field output of it (" + output_name(schedule.output_index) + ")");
    outputs.write_fields(sim, true);
    throw;
  }
  write_impact_metrics(sim, history_path, (fs::path(model.output.dir) / "metrics.csv").string());
  log_info("done: " + std::to_string(sim.clock().step - first_step) + " steps, " +
           std::to_string(sim.neighbour_rebuilds()) + " neighbour-list rebuilds, wall " +
           format_seconds(progress.elapsed()));
  for (const std::string& line : closing_report(model, sim.totals())) log_info(line);
  return kExitOk;
}

}  // namespace hvi::driver
