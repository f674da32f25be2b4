// `hvi material` (material_driver.hpp): the load paths of a material point, the uniaxial-stress
// iteration for the lateral rate, and the command's CSV and MPI behaviour.
#include "hvi/driver/material_driver.hpp"

#include <array>
#include <cmath>
#include <cstdio>
#include <iostream>

#include "hvi/core/error.hpp"
#include "hvi/core/format.hpp"
#include "hvi/core/log.hpp"
#include "hvi/deck/parser.hpp"
#include "hvi/material/material_point.hpp"
#include "hvi/parallel/collective_file.hpp"

namespace hvi::driver {

namespace {

using material::MaterialModel;
using material::PointState;
using VelocityGradient = std::array<double, 9>;  // row-major L_ij = dv_i/dx_j

constexpr double kLateralTolerance = 1e-8;  // |s_yy - p| <= this * |sigma_xx|
constexpr int kMaxLateralIterations = 50;
constexpr std::int64_t kMaxSteps = 100000000;

InputError option_error(const std::string& option, const std::string& message) {
  return InputError({"command line", 0, 0}, option, message);
}

LoadPath parse_load_path(const std::string& name) {
  if (name == "uniaxial_stress") return LoadPath::UniaxialStress;
  if (name == "uniaxial_strain") return LoadPath::UniaxialStrain;
  if (name == "shear") return LoadPath::Shear;
  throw option_error("--path", "unknown load path '" + name + "' (allowed: uniaxial_stress, uniaxial_strain, shear)");
}

// The point advanced over one step of constant L from `state` (which is left as it was); the
// density follows rho_new = rho exp(-dt tr L).
PointState advance(const MaterialModel& model, const PointState& state, const VelocityGradient& L, double dt,
                   double time) {
  PointState next = state;
  material::PointContext context;
  context.time = time;
  const double new_density = state.density * std::exp(-dt * (L[0] + L[4] + L[8]));
  material::update_material_point(model, L.data(), dt, new_density, context, next);
  return next;
}

double axial_stress(const PointState& s) { return s.stress_dev[0] - s.pressure; }
double lateral_stress(const PointState& s) { return s.stress_dev[1] - s.pressure; }

VelocityGradient uniaxial(double axial, double lateral) { return {axial, 0, 0, 0, lateral, 0, 0, 0, lateral}; }

// Uniaxial stress: each step's lateral rate l of L = diag(r, l, l) makes the step end with
// g(l) = s_yy - p = 0. g rises with l: dl widens the point laterally, adding 2G dt dl / 3 to s_yy
// and lowering p by about 2K dt dl, so the elastic slope (2G/3 + 2K) dt starts a secant iteration
// (from the previous step's l) and stands in where the secant is not positive.
// The iteration runs on a copy of the material that accumulates no damage and cannot fail: a
// failed trial point carries no stress and no tension, so it would meet g = 0 trivially (a first
// guess far off the root can fail a ductile point at a huge triaxiality). The step is then taken
// with the real material at the root found, and fails there if the material says so.
class UniaxialStress {
 public:
  UniaxialStress(const MaterialModel& model, double rate, double dt)
      : model_(model), intact_(model), rate_(rate), dt_(dt),
        elastic_slope_((2.0 * model.shear_modulus / 3.0 + 2.0 * material::eos_reference_bulk_modulus(model.eos)) * dt),
        lateral_(-model.poisson_ratio * rate) {
    // No damage accumulates below the triaxiality cutoff (docs/deck.md): with the cutoff at +infinity
    // the copy keeps the step's coupling (start-of-step damage) but never fails.
    intact_.damage.triaxiality_cutoff = HUGE_VAL;
    intact_.damage.spall_pressure.reset();
  }

  PointState step(const PointState& state, double time, int step) {
    double l = lateral_;
    PointState trial = advance(intact_, state, uniaxial(rate_, l), dt_, time);
    double g = lateral_stress(trial);
    double l_previous = l, g_previous = g;
    for (int iteration = 0; std::abs(g) > kLateralTolerance * std::abs(axial_stress(trial)); ++iteration) {
      if (iteration == kMaxLateralIterations)
        throw NumericalError("uniaxial stress: the lateral stress did not vanish at step " + std::to_string(step) +
                             " (s_yy - p = " + format("%g", g) + " Pa, sigma_xx = " + format("%g", axial_stress(trial)) +
                             " Pa)");
      const double secant = iteration > 0 ? (g - g_previous) / (l - l_previous) : 0.0;
      const double slope = secant > 0.0 ? secant : elastic_slope_;
      l_previous = l;
      g_previous = g;
      l -= g / slope;
      trial = advance(intact_, state, uniaxial(rate_, l), dt_, time);
      g = lateral_stress(trial);
    }
    lateral_ = l;
    return advance(model_, state, uniaxial(rate_, l), dt_, time);
  }

 private:
  const MaterialModel& model_;
  MaterialModel intact_;
  double rate_, dt_;
  double elastic_slope_;
  double lateral_;  // the last step's l: the next step's first guess
};

}  // namespace

LoadProgram load_program(const MaterialCommand& command) {
  LoadProgram program;
  if (!command.path)
    throw option_error("--path", "required by hvi material (uniaxial_stress, uniaxial_strain or shear)");
  program.path = parse_load_path(*command.path);
  if (!command.rate) throw option_error("--rate", "required by hvi material (the strain rate in 1/s)");
  if (!(*command.rate > 0.0)) throw option_error("--rate", "must be > 0 (1/s), got " + format("%g", *command.rate));
  program.rate = *command.rate;
  if (!command.to) throw option_error("--to", "required by hvi material (the final strain)");
  if (*command.to == 0.0) throw option_error("--to", "must not be 0 (the final strain; negative for compression)");
  program.to = *command.to;
  if (command.temperature && !(*command.temperature > 0.0))
    throw option_error("--temperature", "must be > 0 (K), got " + format("%g", *command.temperature));
  program.temperature = command.temperature;
  if (command.steps) {
    if (*command.steps < 1 || *command.steps > kMaxSteps)
      throw option_error("--steps", "must be in [1, " + std::to_string(kMaxSteps) + "], got " +
                                        std::to_string(*command.steps));
    program.steps = static_cast<int>(*command.steps);
  }
  return program;
}

std::vector<CurvePoint> material_curve(const MaterialModel& model, const LoadProgram& program) {
  const double rate = std::copysign(program.rate, program.to);  // signed D_xx (or shear rate)
  const double dt = std::abs(program.to) / (program.rate * program.steps);
  PointState state;
  state.density = model.rho0;
  state.internal_energy = 0.0;
  state.pressure = material::eos_pressure(model.eos, model.rho0, 0.0);
  state.temperature = program.temperature.value_or(model.thermal.room_temperature);
  UniaxialStress uniaxial_stress(model, rate, dt);

  std::vector<CurvePoint> curve;
  curve.reserve(program.steps);
  for (int step = 1; step <= program.steps; ++step) {
    const double time = step * dt;
    switch (program.path) {
      case LoadPath::UniaxialStrain:
        state = advance(model, state, uniaxial(rate, 0.0), dt, time);
        break;
      case LoadPath::UniaxialStress:
        state = uniaxial_stress.step(state, time, step);
        break;
      case LoadPath::Shear:
        state = advance(model, state, {0, rate, 0, 0, 0, 0, 0, 0, 0}, dt, time);
        break;
    }
    CurvePoint point;
    point.time = time;
    point.strain = program.to * step / program.steps;  // = rate * time: D_xx (or L_xy) is constant
    point.von_mises = material::von_mises(state.stress_dev);
    point.pressure = state.pressure;
    point.plastic_strain = state.plastic_strain;
    point.plastic_strain_rate = state.plastic_strain_rate;
    point.temperature = state.temperature;
    point.damage = state.damage.damage;
    point.density = state.density;
    point.lateral_stress = lateral_stress(state);
    point.sigma_xx = axial_stress(state);
    curve.push_back(point);
  }
  return curve;
}

void write_curve_csv(std::ostream& out, const std::vector<CurvePoint>& curve) {
  out << "time,strain,von_mises,pressure,plastic_strain,temperature,damage\n";
  char row[256];
  for (const CurvePoint& p : curve) {
    std::snprintf(row, sizeof row, "%.12g,%.12g,%.12g,%.12g,%.12g,%.12g,%.12g\n", p.time, p.strain, p.von_mises,
                  p.pressure, p.plastic_strain, p.temperature, p.damage);
    out << row;
  }
  out.flush();
}

void run_material(const MaterialCommand& command, MPI_Comm comm) {
  const LoadProgram program = load_program(command);
  const deck::FileReader read = [comm](const std::string& path) { return parallel::read_file_on_root(path, comm); };
  const MaterialModel model = MaterialModel::from_deck(deck::parse_material_file(command.file, read));

  int rank = 0;
  MPI_Comm_rank(comm, &rank);
  std::string failure;
  if (rank == 0) {
    try {
      write_curve_csv(std::cout, material_curve(model, program));
    } catch (const NumericalError& error) {
      failure = error.what();
    }
  }
  int length = static_cast<int>(failure.size());
  MPI_Bcast(&length, 1, MPI_INT, 0, comm);
  if (length == 0) return;
  failure.resize(length);
  MPI_Bcast(failure.data(), length, MPI_CHAR, 0, comm);
  log_error("hvi material: " + failure);
  throw NumericalError(failure);
}

}  // namespace hvi::driver
