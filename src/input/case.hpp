// The case file and the law file (docs/design.md): the stages' settings (geometry/specimen_config.hpp,
// lab/test_config.hpp, lab/law_config.hpp) and what only the reports read. The defaults are documented
// once, in README.md ("Case file"); keep both in step.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "lab/law_config.hpp"
#include "lab/test_config.hpp"

namespace cdem {

// What the input stage reads: the lab's case, with the targets and the calibration settings that only
// `cdem run`'s report and `cdem calibrate` read.
struct TargetsConfig {
  std::optional<double> young_modulus, poisson_ratio, compressive_strength, tensile_strength, ductility_D05;
  std::optional<double> fracture_energy;  // J/m^2, the tensile G_F
  std::optional<double> peak_strain;      // in compression; reported by calibrate, not calibrated
};

// `cdem calibrate` (the calibration section of a case; `cdem run` ignores it).
struct CalibrationConfig {
  std::vector<std::string> stages;  // elastic, strength, ductility; default: elastic and strength, and
                                    // ductility when targets.ductility_D05 is given
  // Relative tolerances on the targets.
  double tolerance_young_modulus = 0.01, tolerance_poisson_ratio = 0.01;
  double tolerance_compressive_strength = 0.01, tolerance_tensile_strength = 0.01;
  double tolerance_fracture_energy = 0.10, tolerance_ductility_D05 = 0.10;
  std::vector<double> stiffness_ratios{0, 0.2, 0.4, 0.6, 0.8, 1.0};  // Ks/Kn of the elastic identification
  // Bounds of the free parameters: [low, high].
  std::array<double, 2> bounds_tension_cutoff{0.3e6, 30e6}, bounds_cohesion{0.3e6, 300e6};
  std::array<double, 2> bounds_softening{0.5, 60}, bounds_eta{0.5, 60};
  int max_runs = 60;  // evaluations (parameter sets) in all, the κ sweep included
  int seeds = 3;      // packings each parameter set is tested on: specimen.seed, + 1, ... (their mean is fitted)
};

struct Case : LabCase {
  TargetsConfig targets;
  CalibrationConfig calibration;
};

// Parse and validate; `overrides` are "key.path=value" strings (--set), applied before validation.
// Throws InputError naming the file, the line, the key and what was expected.
Case load_case(const std::string& path, const std::vector<std::string>& overrides = {});
LawCase load_law_case(const std::string& path, const std::vector<std::string>& overrides = {});

}  // namespace cdem
