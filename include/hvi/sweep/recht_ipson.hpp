#pragma once
// The Recht-Ipson residual velocity, v_r = a (v^p - v_bl^p)^(1/p) for v > v_bl (Recht & Ipson 1963;
// thesis 8.1.5), and its least-squares fit to perforating shots (hvi v50, docs/sweep.md).
#include <vector>

namespace hvi::sweep {

struct RechtIpson {
  double a = 1.0;     // the momentum factor: m / (m + m_plug) for a plug that takes all its momentum
  double p = 2.0;     // the exponent: 2 when the plate takes a fixed energy
  double v_bl = 0.0;  // the ballistic limit, m/s
  double rms = 0.0;   // root-mean-square residual of the fit, m/s
  bool p_fitted = false;
};

double recht_ipson_residual(const RechtIpson& model, double speed);

// Fits a, v_bl and p (p in [1, 10]) to the shots (speed v, residual velocity v_r > 0); with fewer
// than four shots p stays 2 and only a and v_bl are fitted. v_bl is sought in [v_stopped, min v):
// `highest_stopped` is the fastest shot that did not perforate (0 when none). Needs two shots.
RechtIpson fit_recht_ipson(const std::vector<double>& speeds, const std::vector<double>& residuals,
                           double highest_stopped);

}  // namespace hvi::sweep
