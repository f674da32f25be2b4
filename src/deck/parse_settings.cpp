// [run], [output], [checkpoint], [sph] and [fem]: run control and discretisation settings.
#include "sections.hpp"

namespace hvi::deck::detail {

RunSettings parse_run(const TableReader& run) {
  run.reject_unknown_keys(
      {"end_time", "cfl", "max_steps", "dt_min", "dt_min_ratio", "energy_error_limit", "rebalance_threshold",
       "progress_interval"});
  RunSettings settings;
  settings.end_time = run.number("end_time", Range::above(0));
  settings.cfl = run.optional_number("cfl", Range::left_open(0, 1));
  settings.max_steps = run.optional_integer("max_steps", Range::at_least(0));
  settings.dt_min = run.optional_number("dt_min", Range::at_least(0)).value_or(settings.dt_min);
  settings.dt_min_ratio = run.optional_number("dt_min_ratio", Range::closed(0, 1)).value_or(settings.dt_min_ratio);
  settings.energy_error_limit =
      run.optional_number("energy_error_limit", Range::at_least(0)).value_or(settings.energy_error_limit);
  settings.rebalance_threshold =
      run.optional_number("rebalance_threshold", Range::above(1)).value_or(settings.rebalance_threshold);
  settings.progress_interval =
      run.optional_number("progress_interval", Range::above(0)).value_or(settings.progress_interval);
  return settings;
}

OutputSettings parse_output(const TableReader& output) {
  output.reject_unknown_keys({"dir", "interval", "history_interval", "fields"});
  // The optional per-item fields of docs/output.md (position, id and body are always written).
  static const std::vector<std::string_view> kFields = {
      "velocity", "density",     "pressure",         "von_mises",       "plastic_strain",
      "damage",   "temperature", "smoothing_length", "internal_energy", "stress",
      "mass",     "rank",        "initial_position"};
  OutputSettings settings;
  settings.dir = output.optional_string("dir").value_or("");
  settings.interval = output.optional_number("interval", Range::at_least(0)).value_or(settings.interval);
  settings.history_interval =
      output.optional_number("history_interval", Range::at_least(0)).value_or(settings.history_interval);
  settings.fields = output.optional_name_list("fields", kFields).value_or(settings.fields);
  return settings;
}

CheckpointSettings parse_checkpoint(const TableReader& checkpoint) {
  checkpoint.reject_unknown_keys({"interval", "wall_interval", "keep"});
  CheckpointSettings settings;
  settings.interval = checkpoint.optional_number("interval", Range::above(0));
  settings.wall_interval =
      checkpoint.optional_number("wall_interval", Range::at_least(0)).value_or(settings.wall_interval);
  if (auto keep = checkpoint.optional_integer("keep", Range::closed(1, 1e6)))
    settings.keep = static_cast<int>(*keep);
  return settings;
}

const std::vector<Option<ElementKind>> kElementKinds = {{"one_point", ElementKind::OnePoint},
                                                        {"bbar", ElementKind::BBar},
                                                        {"assumed_strain", ElementKind::AssumedStrain}};
const std::vector<Option<HourglassKind>> kHourglassKinds = {{"viscous", HourglassKind::Viscous},
                                                            {"stiffness", HourglassKind::Stiffness}};

namespace {

const std::vector<Option<KernelKind>> kKernels = {{"cubic_spline", KernelKind::CubicSpline},
                                                  {"wendland_c2", KernelKind::WendlandC2},
                                                  {"quintic_spline", KernelKind::QuinticSpline}};
const std::vector<Option<Formulation>> kFormulations = {{"symmetric", Formulation::Symmetric},
                                                        {"fluid", Formulation::Fluid},
                                                        {"total_lagrangian", Formulation::TotalLagrangian}};
const std::vector<Option<SmoothingUpdate>> kSmoothingUpdates = {{"divergence", SmoothingUpdate::Divergence},
                                                                {"density", SmoothingUpdate::Density},
                                                                {"constant", SmoothingUpdate::Constant}};

const std::vector<Option<EnergyUpdate>> kEnergyUpdates = {{"material", EnergyUpdate::Material},
                                                          {"compatible", EnergyUpdate::Compatible}};

const std::vector<Option<ViscositySwitch>> kViscositySwitches = {{"none", ViscositySwitch::None},
                                                                 {"balsara", ViscositySwitch::Balsara}};

ArtificialViscosity parse_viscosity(const TableReader& viscosity) {
  viscosity.reject_unknown_keys({"alpha", "beta", "eps", "switch"});
  ArtificialViscosity out;
  out.alpha = viscosity.optional_number("alpha", Range::at_least(0)).value_or(out.alpha);
  out.beta = viscosity.optional_number("beta", Range::at_least(0)).value_or(out.beta);
  out.eps = viscosity.optional_number("eps", Range::above(0)).value_or(out.eps);
  out.limiter = viscosity.optional_choice("switch", kViscositySwitches).value_or(out.limiter);
  return out;
}

}  // namespace

SphSettings parse_sph(const TableReader& sph) {
  sph.reject_unknown_keys({"kernel", "formulation", "h_factor", "h_update", "viscosity", "skin", "h_range",
                           "gradient_correction", "failure_visibility", "vacuum_density_ratio", "energy"});
  SphSettings settings;
  settings.kernel = sph.optional_choice("kernel", kKernels).value_or(settings.kernel);
  settings.formulation = sph.optional_choice("formulation", kFormulations).value_or(settings.formulation);
  settings.h_factor = sph.optional_number("h_factor", Range::closed(1.0, 3.0)).value_or(settings.h_factor);
  settings.h_update = sph.optional_choice("h_update", kSmoothingUpdates).value_or(settings.h_update);
  if (auto viscosity = sph.optional_table("viscosity")) settings.viscosity = parse_viscosity(*viscosity);
  settings.energy = sph.optional_choice("energy", kEnergyUpdates).value_or(settings.energy);
  // The pair work is written for the symmetric pair forces (equal and opposite); the fluid form's are
  // not, and the total-Lagrangian form has its own force loop.
  if (settings.energy == EnergyUpdate::Compatible && settings.formulation != Formulation::Symmetric)
    sph.fail("energy", "'compatible' needs formulation = \"symmetric\" (the pair work is that of equal and "
                       "opposite pair forces)");
  settings.skin = sph.optional_number("skin", Range::left_open(0, 1)).value_or(settings.skin);
  settings.gradient_correction = sph.optional_bool("gradient_correction").value_or(settings.gradient_correction);
  settings.failure_visibility = sph.optional_bool("failure_visibility").value_or(settings.failure_visibility);
  settings.vacuum_density_ratio =
      sph.optional_number("vacuum_density_ratio", Range::right_open(0, 1)).value_or(settings.vacuum_density_ratio);
  if (auto range = sph.optional_numbers<2>("h_range")) {
    const auto [min_ratio, max_ratio] = *range;
    if (!(min_ratio > 0 && min_ratio <= 1 && max_ratio >= 1))
      sph.fail("h_range", "must be [min_ratio, max_ratio] with 0 < min_ratio <= 1 <= max_ratio, got [" +
                              format_number(min_ratio) + ", " + format_number(max_ratio) + "]");
    settings.h_min_ratio = min_ratio;
    settings.h_max_ratio = max_ratio;
  }
  return settings;
}

FemSettings parse_fem(const TableReader& fem) {
  fem.reject_unknown_keys({"element", "hourglass", "bulk_viscosity", "erosion"});
  FemSettings settings;
  settings.element = fem.optional_choice("element", kElementKinds).value_or(settings.element);
  if (auto hourglass = fem.optional_table("hourglass")) {
    hourglass->reject_unknown_keys({"kind", "coefficient"});
    settings.hourglass = hourglass->optional_choice("kind", kHourglassKinds).value_or(settings.hourglass);
    settings.hourglass_coefficient = hourglass->optional_number("coefficient", Range::at_least(0))
                                         .value_or(settings.hourglass_coefficient);
  }
  if (auto bulk = fem.optional_table("bulk_viscosity")) {
    bulk->reject_unknown_keys({"linear", "quadratic"});
    settings.bulk_linear = bulk->optional_number("linear", Range::at_least(0)).value_or(settings.bulk_linear);
    settings.bulk_quadratic =
        bulk->optional_number("quadratic", Range::at_least(0)).value_or(settings.bulk_quadratic);
  }
  if (auto erosion = fem.optional_table("erosion")) {
    erosion->reject_unknown_keys({"failed", "plastic_strain", "time_step"});
    settings.erode_failed = erosion->optional_bool("failed").value_or(settings.erode_failed);
    settings.erosion_plastic_strain =
        erosion->optional_number("plastic_strain", Range::above(0)).value_or(settings.erosion_plastic_strain);
    settings.erosion_time_step =
        erosion->optional_number("time_step", Range::at_least(0)).value_or(settings.erosion_time_step);
  }
  return settings;
}

}  // namespace hvi::deck::detail
