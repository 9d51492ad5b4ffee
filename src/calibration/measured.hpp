// What a calibration reads of a virtual test, and the spread of an ensemble of them.
#pragma once
#include <cstdint>
#include <optional>

#include "lab/uniaxial_test.hpp"

namespace cdem {

// The sample standard deviation of each quantity of Measured over an ensemble of packings.
struct MeasuredSpread {
  double young_modulus = 0, poisson_ratio = 0, peak_stress = 0, peak_strain = 0;
  std::optional<double> ductility_D05, fracture_energy, post_peak_work;
};

// What a calibration reads of a test.
struct Measured {
  double young_modulus = 0, poisson_ratio = 0;  // Pa, -
  double peak_stress = 0, peak_strain = 0;      // Pa, -
  std::optional<double> ductility_D05;          // compression
  std::optional<double> fracture_energy;        // tension: the links' cracking dissipation per area, J/m^2
  std::optional<double> post_peak_work;         // tension: the curve's post-peak work on the crack opening, J/m^2
  std::uint64_t steps = 0;
  bool quasi_static = true;
  StopReason stop_reason = StopReason::running;
  int members = 1;                      // packings (seeds) averaged
  std::optional<MeasuredSpread> spread;  // over the members, when more than one
};

}  // namespace cdem
