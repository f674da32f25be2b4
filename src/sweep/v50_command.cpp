// hvi v50: the ballistic limit by bisection on metrics.csv's `perforated`, each shot a case of
// case_runner with the speed put into the --set values as {speed}, and the Recht-Ipson fit to the
// perforating shots (docs/sweep.md "The ballistic limit").
#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <iostream>
#include <map>

#include "case_runner.hpp"
#include "hvi/core/error.hpp"
#include "hvi/sweep/recht_ipson.hpp"
#include "hvi/sweep/sweep.hpp"

namespace hvi::sweep {

namespace {

namespace fs = std::filesystem;

struct Shot {
  double speed = 0.0;
  bool perforated = false;
  double residual = 0.0;   // m/s
  double plug_mass = 0.0;  // kg, 0 without a plug
};

double speed_option(const std::string& option, const std::string& text) {
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  if (text.empty() || *end != '\0' || !std::isfinite(x) || x <= 0)
    throw InputError({"command line", 0, 0}, option, "expected a positive speed in m/s, got '" + text + "'");
  return x;
}

double metric(const detail::CaseResult& result, const std::string& name, const std::string& folder) {
  for (const auto& [key, value] : result.metrics)
    if (key == name) return std::strtod(value.c_str(), nullptr);
  throw InputError({folder + "/metrics.csv", 0, 0}, name,
                   "missing: hvi v50 needs the deck's [metrics] impactor and target (docs/deck.md [metrics])");
}

class Bisection {
 public:
  explicit Bisection(detail::JobSettings job) : job_(std::move(job)) {}

  // Runs (or keeps) the shot at `speed`; a shot that fails stops hvi v50 with exit 1.
  const Shot& shoot(double speed) {
    const std::string text = detail::number_text(speed);
    if (const auto known = shots_.find(speed); known != shots_.end()) return known->second;
    // The speed is a sweep variable: {speed} in the --set values takes each shot's value.
    const std::vector<Variation> speed_variable = {{"speed", {text}, true}};
    const std::vector<std::string> overrides = case_overrides(speed_variable, {text}, job_.sets);
    const fs::path folder = fs::path(job_.out) / ("v_" + text);
    const detail::CaseResult result = detail::run_case(job_, folder, overrides, "speed = " + text + " m/s");
    if (result.exit_code != 0) throw CaseFailed{text, result.exit_code, folder.string() + ".log"};
    Shot shot;
    shot.speed = speed;
    shot.perforated = metric(result, "perforated", folder.string()) == 1.0;
    shot.residual = metric(result, "residual_velocity", folder.string());
    const double plug = metric(result, "plug_mass", folder.string());
    shot.plug_mass = std::isnan(plug) ? 0.0 : plug;
    order_.push_back(speed);
    return shots_[speed] = shot;
  }

  std::vector<Shot> in_order() const {
    std::vector<Shot> out;
    for (double speed : order_) out.push_back(shots_.at(speed));
    return out;
  }

  struct CaseFailed {
    std::string speed;
    int code;
    std::string log;
  };

 private:
  detail::JobSettings job_;
  std::map<double, Shot> shots_;
  std::vector<double> order_;
};

}  // namespace

int run_v50_command(int argc, char** argv) {
  try {
    detail::JobSettings job;
    if (const char* mpiexec = std::getenv("HVI_MPIEXEC")) job.mpiexec = mpiexec;
    std::optional<double> low, high;
    double tolerance = 10.0;
    std::vector<double> also;
    std::vector<std::string> positional;
    for (int i = 2; i < argc; ++i) {  // argv[1] is "v50"
      const std::string arg = argv[i];
      if (detail::take_job_option(job, argc, argv, i)) continue;
      if (arg == "--low" || arg == "--high" || arg == "--tolerance" || arg == "--also") {
        if (i + 1 >= argc) throw InputError({"command line", 0, 0}, arg, "needs a value");
        const std::string value = argv[++i];
        if (arg == "--low") low = speed_option(arg, value);
        if (arg == "--high") high = speed_option(arg, value);
        if (arg == "--tolerance") tolerance = speed_option(arg, value);
        if (arg == "--also")
          for (std::size_t start = 0, end = 0; end != std::string::npos; start = end + 1) {
            end = value.find(',', start);
            also.push_back(speed_option(arg, value.substr(start, end == std::string::npos ? end : end - start)));
          }
      } else if (!arg.empty() && arg[0] == '-') {
        throw InputError({"command line", 0, 0}, arg,
                         "unknown option of hvi v50 (--low, --high, --tolerance, --also, --set, --out, --ranks, "
                         "--mpiexec, --max-steps)");
      } else {
        positional.push_back(arg);
      }
    }
    if (positional.size() != 1) throw InputError({"command line", 0, 0}, "v50", "expects exactly one deck");
    job.deck = positional[0];
    detail::check_job(job, "v50");
    if (!low || !high) throw InputError({"command line", 0, 0}, low ? "--high" : "--low", "is required");
    if (*low >= *high) throw InputError({"command line", 0, 0}, "--low", "must be below --high");
    if (std::none_of(job.sets.begin(), job.sets.end(), [](const std::string& s) { return s.find("{speed}") != s.npos; }))
      throw InputError({"command line", 0, 0}, "--set",
                       "hvi v50 varies the impact speed through {speed} in a --set value, e.g. --set "
                       "'body.projectile.velocity=[0, 0, -{speed}]'");
    if (job.out.empty()) job.out = (fs::path("out") / ("v50_" + fs::path(job.deck).stem().string())).string();
    fs::create_directories(job.out);
    std::cout << "hvi v50: " << job.deck << " between " << *low << " and " << *high << " m/s to " << tolerance
              << " m/s, in " << job.out << "\n";

    Bisection bisection(job);
    double stopped = *low, perforated = *high;
    if (bisection.shoot(stopped).perforated) {
      std::cerr << "command line: error: '--low': the shot at " << stopped << " m/s perforates: lower --low\n";
      return kExitOther;
    }
    if (!bisection.shoot(perforated).perforated) {
      std::cerr << "command line: error: '--high': the shot at " << perforated << " m/s does not perforate: raise --high\n";
      return kExitOther;
    }
    while (perforated - stopped > tolerance) {
      const double middle = 0.5 * (stopped + perforated);
      (bisection.shoot(middle).perforated ? perforated : stopped) = middle;
    }
    for (double speed : also) bisection.shoot(speed);
    const double v50 = 0.5 * (stopped + perforated);

    // v50.csv: the shots in the order they ran, then the bisection's v50 (scripts/plot_v50.py).
    const std::vector<Shot> shots = bisection.in_order();
    std::ofstream table(fs::path(job.out) / "v50.csv");
    table << "speed_m_s,perforated,residual_velocity_m_s,plug_mass_kg\n";
    for (const Shot& shot : shots)
      table << detail::number_text(shot.speed) << "," << shot.perforated << "," << detail::number_text(shot.residual)
            << "," << detail::number_text(shot.plug_mass) << "\n";
    table << "v50," << detail::number_text(v50) << ",,\n";
    std::cout << "hvi v50: v50 = " << detail::number_text(v50) << " m/s (stopped at " << detail::number_text(stopped)
              << ", perforated at " << detail::number_text(perforated) << "; " << shots.size() << " shots)\n";

    // Recht-Ipson to the perforating shots, above the fastest stopped one.
    std::vector<double> speeds, residuals;
    double highest_stopped = 0.0;
    for (const Shot& shot : shots) {
      if (!shot.perforated) highest_stopped = std::max(highest_stopped, shot.speed);
    }
    for (const Shot& shot : shots)
      if (shot.perforated && shot.residual > 0 && shot.speed > highest_stopped)
        speeds.push_back(shot.speed), residuals.push_back(shot.residual);
    std::ofstream fit_table(fs::path(job.out) / "v50_fit.csv");
    fit_table << "quantity,value,unit\nv50," << detail::number_text(v50) << ",m/s\nstopped_at,"
              << detail::number_text(stopped) << ",m/s\nperforated_at," << detail::number_text(perforated) << ",m/s\n";
    if (speeds.size() >= 2) {
      const RechtIpson fit = fit_recht_ipson(speeds, residuals, highest_stopped);
      std::cout << "hvi v50: Recht-Ipson fit to " << speeds.size() << " perforating shots: a = " << fit.a
                << ", p = " << fit.p << (fit.p_fitted ? "" : " (fixed: fewer than 4 shots)") << ", v_bl = " << fit.v_bl
                << " m/s, rms " << fit.rms << " m/s"
                << (fit.v_bl - highest_stopped < 1e-9 * fit.v_bl ? " (v_bl at its bound, the fastest stopped shot)" : "")
                << "\n";
      fit_table << "recht_ipson_a," << detail::number_text(fit.a) << ",1\nrecht_ipson_p," << detail::number_text(fit.p)
                << ",1\nrecht_ipson_v_bl," << detail::number_text(fit.v_bl) << ",m/s\nrecht_ipson_rms,"
                << detail::number_text(fit.rms) << ",m/s\n";
    } else {
      std::cout << "hvi v50: " << speeds.size()
                << " perforating shot(s) with a residual velocity: no Recht-Ipson fit (--also adds faster shots)\n";
    }
    return kExitOk;
  } catch (const InputError& error) {
    std::cerr << error.what() << "\n";
    return kExitBadInput;
  } catch (const Bisection::CaseFailed& failed) {
    std::cerr << "hvi v50: the shot at " << failed.speed << " m/s failed with exit code " << failed.code << " (see "
              << failed.log << ")\n";
    return kExitOther;
  }
}

}  // namespace hvi::sweep
