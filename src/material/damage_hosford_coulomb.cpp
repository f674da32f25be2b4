// Hosford-Coulomb (thesis 4.1.23-4.1.26, after Marcadet and Roth-Mohr): f = 1 / eps_f with
//   eps_f = b (1 + c)^(1/n) [ (1/2 ((f1 - f2)^a + (f2 - f3)^a + (f1 - f3)^a))^(1/a) + c (2 eta + f1 + f3) ]^(-1/n).
// The Lode functions f_i (4.1.25) are the principal deviatoric stresses over sigma_eq, f_i = s_i / sigma_eq,
// with the Lode parameter Theta_bar = 1 - 6 Theta / pi in [-1, 1] (uniaxial tension 1, shear 0,
// compression -1). The printed thesis differs in two places: 4.1.24 reads 1 - 2 Theta / pi, which maps
// Theta in [0, pi/3] onto [1/3, 1] only, and 4.1.26 prints b (1 + c)^(-1/n) [...]^(1/n), whose powers
// are those of 1/eps_f but with b where 1/b belongs. With this eps_f, b is the failure strain in
// uniaxial tension (eta = 1/3, f = (2/3, -1/3, -1/3): the bracket is 1 + c).
#include <algorithm>
#include <cmath>

#include "damage_models.hpp"

namespace hvi::material::detail {

double hosford_coulomb_damage_rate(const deck::DamageParams& params, const DamageInput& in,
                                   const StressState& stress) {
  if (!(stress.sigma_eq > 0.0)) return 0.0;  // no deviator: no Lode angle, no ductile damage
  const PrincipalValues s = principal_deviator(in.stress_dev);
  const double f1 = s.s1 / stress.sigma_eq, f2 = s.s2 / stress.sigma_eq, f3 = s.s3 / stress.sigma_eq;
  const double a = params.hc_a, c = params.hc_c, n = params.hc_n;
  // The differences are >= 0 by the ordering; max() keeps round-off out of a fractional power.
  const double sum = std::pow(std::max(f1 - f2, 0.0), a) + std::pow(std::max(f2 - f3, 0.0), a) +
                     std::pow(std::max(f1 - f3, 0.0), a);
  const double bracket = std::pow(0.5 * sum, 1.0 / a) + c * (2.0 * stress.triaxiality + f1 + f3);
  // A bracket <= 0 (strong compression) has no finite failure strain: no damage.
  if (!(bracket > 0.0)) return 0.0;
  const double eps_f = params.hc_b * std::pow(1.0 + c, 1.0 / n) * std::pow(bracket, -1.0 / n);
  return 1.0 / regularised_failure_strain(params, eps_f, in.size);
}

}  // namespace hvi::material::detail
