#include "hvi/sweep/recht_ipson.hpp"

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <stdexcept>

namespace hvi::sweep {

namespace {

// The minimum of f on [lo, hi]: a grid to find the basin, then golden sections inside it (the
// residual sum is smooth but need not be unimodal over the whole interval).
double minimise(const std::function<double(double)>& f, double lo, double hi) {
  constexpr int kGrid = 64;
  int best = 0;
  double best_value = std::numeric_limits<double>::infinity();
  for (int i = 0; i <= kGrid; ++i) {
    const double value = f(lo + (hi - lo) * i / kGrid);
    if (value < best_value) best_value = value, best = i;
  }
  double a = lo + (hi - lo) * std::max(best - 1, 0) / kGrid;
  double b = lo + (hi - lo) * std::min(best + 1, kGrid) / kGrid;
  const double ratio = (std::sqrt(5.0) - 1.0) / 2.0;
  double c = b - ratio * (b - a), d = a + ratio * (b - a);
  double fc = f(c), fd = f(d);
  for (int k = 0; k < 100 && b - a > 1e-13 * std::max(std::abs(a), std::abs(b)); ++k) {
    if (fc < fd) {
      b = d, d = c, fd = fc;
      c = b - ratio * (b - a), fc = f(c);
    } else {
      a = c, c = d, fc = fd;
      d = a + ratio * (b - a), fd = f(d);
    }
  }
  return 0.5 * (a + b);
}

// For fixed p and v_bl the best a is linear least squares; returns the residual sum and sets a.
double residual_sum(const std::vector<double>& v, const std::vector<double>& y, double p, double v_bl, double& a) {
  double fy = 0.0, ff = 0.0;
  std::vector<double> f(v.size());
  for (std::size_t i = 0; i < v.size(); ++i) {
    f[i] = std::pow(std::max(std::pow(v[i], p) - std::pow(v_bl, p), 0.0), 1.0 / p);
    fy += f[i] * y[i];
    ff += f[i] * f[i];
  }
  a = ff > 0 ? fy / ff : 0.0;
  double sum = 0.0;
  for (std::size_t i = 0; i < v.size(); ++i) sum += (y[i] - a * f[i]) * (y[i] - a * f[i]);
  return sum;
}

}  // namespace

double recht_ipson_residual(const RechtIpson& model, double speed) {
  if (speed <= model.v_bl) return 0.0;
  return model.a * std::pow(std::pow(speed, model.p) - std::pow(model.v_bl, model.p), 1.0 / model.p);
}

RechtIpson fit_recht_ipson(const std::vector<double>& speeds, const std::vector<double>& residuals,
                           double highest_stopped) {
  if (speeds.size() != residuals.size() || speeds.size() < 2)
    throw std::invalid_argument("fit_recht_ipson: needs two shots or more");
  const double slowest = *std::min_element(speeds.begin(), speeds.end());
  const double lo = std::clamp(highest_stopped, 0.0, slowest);
  RechtIpson fit;
  fit.p_fitted = speeds.size() >= 4;
  double a = 0.0;
  const auto best_v_bl = [&](double p) {
    return minimise([&](double v_bl) { return residual_sum(speeds, residuals, p, v_bl, a); }, lo, slowest);
  };
  if (fit.p_fitted) {
    // p on a log scale: as many shots lie near p = 1.5 as near p = 6.
    const double log_p = minimise([&](double q) { return residual_sum(speeds, residuals, std::exp(q), best_v_bl(std::exp(q)), a); },
                                  0.0, std::log(10.0));
    fit.p = std::exp(log_p);
  }
  fit.v_bl = best_v_bl(fit.p);
  fit.rms = std::sqrt(residual_sum(speeds, residuals, fit.p, fit.v_bl, a) / static_cast<double>(speeds.size()));
  fit.a = a;
  return fit;
}

}  // namespace hvi::sweep
