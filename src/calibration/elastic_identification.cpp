#include "calibration/elastic_identification.hpp"

#include <fmt/format.h>

#include <cmath>
#include <set>

#include "core/error.hpp"

namespace cdem {

MicroMacroFit fit_micro_macro(const std::vector<StiffnessRatioPoint>& points, double input_modulus) {
  std::set<double> distinct;
  for (const auto& p : points) distinct.insert(p.stiffness_ratio);
  if (points.size() < 3 || distinct.size() < 2)
    throw InputError(fmt::format("the alpha, beta, gamma fit needs at least 3 elastic tests at 2 or more values of "
                                 "Ks/Kn; got {} tests at {} values",
                                 points.size(), distinct.size()));
  // nu (alpha + kappa) = 1 - kappa, linear in alpha: alpha = sum nu (1 - kappa - kappa nu) / sum nu^2.
  double num = 0, den = 0;
  for (const auto& p : points) {
    num += p.poisson_ratio * (1 - p.stiffness_ratio - p.stiffness_ratio * p.poisson_ratio);
    den += p.poisson_ratio * p.poisson_ratio;
  }
  if (!(den > 0) || !(num / den > 0))
    throw InputError("the measured Poisson's ratios give no positive alpha: nu must fall as Ks/Kn rises");
  MicroMacroFit fit;
  const double alpha = num / den;
  // y = E / E_input (alpha + kappa) = beta + gamma kappa: a straight line in kappa.
  double sk = 0, sy = 0, skk = 0, sky = 0;
  const double n = static_cast<double>(points.size());
  for (const auto& p : points) {
    const double y = p.young_modulus / input_modulus * (alpha + p.stiffness_ratio);
    sk += p.stiffness_ratio, sy += y, skk += p.stiffness_ratio * p.stiffness_ratio, sky += p.stiffness_ratio * y;
  }
  const double gamma = (n * sky - sk * sy) / (n * skk - sk * sk);
  const double beta = (sy - gamma * sk) / n;
  fit.coefficients = {alpha, beta, gamma};
  double e_nu = 0, e_E = 0;
  for (const auto& p : points) {
    const double k = p.stiffness_ratio;
    e_nu += std::pow(p.poisson_ratio - (1 - k) / (alpha + k), 2);
    e_E += std::pow((p.young_modulus - input_modulus * (beta + gamma * k) / (alpha + k)) / input_modulus, 2);
  }
  fit.rms_poisson = std::sqrt(e_nu / n);
  fit.rms_modulus = std::sqrt(e_E / n);
  return fit;
}

double max_poisson_ratio(const MicroMacro& m) { return 1.0 / m.alpha; }

}  // namespace cdem
