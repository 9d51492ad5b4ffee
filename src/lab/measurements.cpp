#include "lab/measurements.hpp"

#include <fmt/format.h>

#include <Eigen/Dense>
#include <cmath>

#include "core/error.hpp"

namespace cdem {
namespace {

void require_same_size(std::size_t expected, std::size_t got, const char* what, const char* caller) {
  if (got != expected) throw RunError(fmt::format("{}: {} has {} entries, expected {}", caller, what, got, expected));
}

// Slope of y against x by least squares with intercept, over the indices in `use`; centred sums
// (two passes) so that an offset in x or y costs no digits.
double slope(const std::vector<double>& x, const std::vector<double>& y, const std::vector<std::size_t>& use) {
  double x_mean = 0, y_mean = 0;
  for (std::size_t i : use) {
    x_mean += x[i];
    y_mean += y[i];
  }
  x_mean /= static_cast<double>(use.size());
  y_mean /= static_cast<double>(use.size());
  double sxx = 0, sxy = 0;
  for (std::size_t i : use) {
    sxx += (x[i] - x_mean) * (x[i] - x_mean);
    sxy += (x[i] - x_mean) * (y[i] - y_mean);
  }
  return sxy / sxx;
}

}  // namespace

std::vector<std::uint8_t> interior_particles(const std::vector<Vec3>& initial_position,
                                             const std::vector<std::uint8_t>& group,
                                             const std::vector<bool>& near_surface, double x_low_face,
                                             double x_high_face, double margin) {
  const std::size_t n = initial_position.size();
  require_same_size(n, group.size(), "group", "interior_particles");
  if (!near_surface.empty()) require_same_size(n, near_surface.size(), "near_surface", "interior_particles");
  std::vector<std::uint8_t> selected(n, 0);
  for (std::size_t i = 0; i < n; ++i) {
    const double x = initial_position[i].x;
    const bool flagged = !near_surface.empty() && near_surface[i];
    selected[i] = group[i] == 0 && !flagged && x >= x_low_face + margin && x <= x_high_face - margin;
  }
  return selected;
}

StrainFit fit_strain(const std::vector<Vec3>& initial_position, const std::vector<Vec3>& position,
                     const std::vector<std::uint8_t>& selected) {
  const std::size_t n = initial_position.size();
  require_same_size(n, position.size(), "position", "fit_strain");
  require_same_size(n, selected.size(), "selected", "fit_strain");
  StrainFit fit;
  Vec3 x_mean;
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected[i]) continue;
    ++fit.particles;
    x_mean += initial_position[i];
    fit.mean_displacement += position[i] - initial_position[i];
  }
  if (fit.particles < 4)
    throw RunError(fmt::format("strain fit: {} DEs selected, at least 4 needed (a larger specimen, or a smaller "
                               "margin from the platens and surfaces)", fit.particles));
  x_mean = x_mean / static_cast<double>(fit.particles);
  fit.mean_displacement = fit.mean_displacement / static_cast<double>(fit.particles);

  // Normal equations of the centred fit: G M = B with M = sum dX dX^T and B = sum du dX^T
  // (the intercept drops out once X and u are centred on their means).
  Eigen::Matrix3d m = Eigen::Matrix3d::Zero(), b = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    if (!selected[i]) continue;
    const Vec3 dx = initial_position[i] - x_mean;
    const Vec3 du = position[i] - initial_position[i] - fit.mean_displacement;
    const Eigen::Vector3d ex(dx.x, dx.y, dx.z), eu(du.x, du.y, du.z);
    m += ex * ex.transpose();
    b += eu * ex.transpose();
  }
  // M = V diag(lambda) V^T (ascending lambda): coplanar or collinear DEs make lambda_min vanish; the
  // relative bound (a cloud 1e-5 times thinner than long) keeps that test unit-free. G = B V
  // diag(1/lambda) V^T uses fixed-size products only: a solve with a matrix right-hand side pulls in
  // Eigen's blocked GEMM, which GCC 12 flags (falsely, maybe-uninitialized) under -march=native.
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> spread(m);
  const Eigen::Vector3d lambda = spread.eigenvalues();
  if (!(lambda[0] > 1e-10 * lambda[2]))
    throw RunError(fmt::format("strain fit: the {} selected DEs are (nearly) coplanar; the fit needs a 3D cloud",
                               fit.particles));
  const Eigen::Matrix3d& v = spread.eigenvectors();
  const Eigen::Matrix3d g = b * v * lambda.cwiseInverse().asDiagonal() * v.transpose();
  fit.strain = {g(0, 0), g(1, 1), g(2, 2), 0.5 * (g(1, 2) + g(2, 1)), 0.5 * (g(0, 2) + g(2, 0)),
                0.5 * (g(0, 1) + g(1, 0))};
  return fit;
}

PeakResult find_peak(const std::vector<double>& strain, const std::vector<double>& stress) {
  require_same_size(strain.size(), stress.size(), "stress", "find_peak");
  if (stress.empty()) throw RunError("find_peak: the stress-strain curve has no point");
  PeakResult p;
  for (std::size_t i = 1; i < stress.size(); ++i)
    if (std::abs(stress[i]) > std::abs(stress[p.index])) p.index = i;
  p.stress = stress[p.index];
  p.strain = strain[p.index];
  const double half = 0.5 * std::abs(p.stress);
  for (std::size_t j = p.index + 1; j < stress.size(); ++j) {
    const double above = std::abs(stress[j - 1]), below = std::abs(stress[j]);
    if (below > half) continue;
    // above > half >= below: the crossing lies between samples j-1 and j.
    const double t = (above - half) / (above - below);
    p.strain_at_half = strain[j - 1] + t * (strain[j] - strain[j - 1]);
    p.ductility_D05 = *p.strain_at_half - p.strain;
    break;
  }
  return p;
}

FractureEnergy fracture_energy(const std::vector<double>& strain, const std::vector<double>& stress, double young_modulus,
                               double gauge_length) {
  if (!(young_modulus > 0)) throw RunError(fmt::format("fracture_energy: E = {} Pa, expected > 0", young_modulus));
  const PeakResult peak = find_peak(strain, stress);
  FractureEnergy g;
  auto opening = [&](std::size_t k) { return gauge_length * (strain[k] - stress[k] / young_modulus); };
  for (std::size_t k = peak.index + 1; k < stress.size(); ++k)
    g.energy += 0.5 * (stress[k] + stress[k - 1]) * (opening(k) - opening(k - 1));
  g.end_stress = peak.stress != 0 ? stress.back() / peak.stress : 0.0;
  return g;
}

ElasticFit fit_elastic(const std::vector<double>& strain_axial, const std::vector<double>& strain_lateral,
                       const std::vector<double>& stress, double low, double high) {
  require_same_size(stress.size(), strain_axial.size(), "strain_axial", "fit_elastic");
  require_same_size(stress.size(), strain_lateral.size(), "strain_lateral", "fit_elastic");
  const PeakResult peak = find_peak(strain_axial, stress);
  ElasticFit fit;
  fit.stress_low = low * std::abs(peak.stress);
  fit.stress_high = high * std::abs(peak.stress);
  std::vector<std::size_t> use;
  for (std::size_t i = 0; i < peak.index; ++i)
    if (std::abs(stress[i]) >= fit.stress_low && std::abs(stress[i]) <= fit.stress_high) use.push_back(i);
  fit.points = use.size();
  bool spread = false;  // the slopes need two distinct strains
  for (std::size_t i : use) spread = spread || strain_axial[i] != strain_axial[use.front()];
  if (use.size() < 3 || !spread)
    throw RunError(fmt::format("elastic fit: {} curve points before the peak have |stress| within [{:g}, {:g}] x "
                               "peak, and at least 3 of different strains are needed; lower the output interval "
                               "of the curve", use.size(), low, high));
  fit.young_modulus = slope(strain_axial, stress, use);
  fit.poisson_ratio = -slope(strain_axial, strain_lateral, use);
  return fit;
}

}  // namespace cdem
