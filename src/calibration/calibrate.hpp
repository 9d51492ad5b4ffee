// The calibration of a concrete's local parameters from its measured E, nu, fc, ft (and G_F, D0.5),
// in the paper's order (sections 3.2, 3.3, 4.4, 4.5):
//   elastic    alpha, beta, gamma from elastic tests at Ks/Kn from 0 to 1 (Fig. 8), then the input
//              modulus (E is linear in it) and Poisson's ratio of Eq. 2 until E and nu are met;
//   strength   T and zeta from tension for ft and the fracture energy G_F (the paper's "rather
//              brittle" tension, made a criterion), together, then C0 from compression for fc (eta
//              when fc no longer grows with C0);
//   ductility  eta for D0.5 in compression, C0 again for fc (beyond the paper).
// Each unknown is found on a response that must be monotone in it (calibration/monotone_root.hpp).
// With several packings (Evaluator::packing_count) the stages run on the first alone, then on all
// of them from that point, fitting their mean (calibration/ensemble.hpp).
#pragma once
#include <functional>
#include <optional>
#include <string>
#include <vector>

#include "calibration/elastic_identification.hpp"
#include "calibration/evaluator.hpp"

namespace cdem {

struct CalibrationTargets {
  double young_modulus = 0, poisson_ratio = 0, compressive_strength = 0, tensile_strength = 0;  // Pa, -, Pa, Pa
  double fracture_energy = 0;            // J/m^2
  bool fracture_energy_estimated = false;  // from fib Model Code 2010, G_F = 73 fcm^0.18
  std::optional<double> ductility_D05, peak_strain;
};

// The targets of a case; throws InputError naming the missing ones.
CalibrationTargets calibration_targets(const Case& c);

struct CalibrationOutcome {
  Material material;        // the identified parameters
  MicroMacroFit elastic_fit;  // of the identification tests
  std::vector<StiffnessRatioPoint> identification;
  std::optional<Measured> elastic, compression, tension;  // the tests at the final parameters
  bool converged = false;   // every stage ran to its end and the final tests meet every target in tolerance
  bool finished = false;    // every stage ran to its end (converged or not)
  std::string stopped;      // why it stopped before convergence (empty when converged)
  int members = 1;          // packings (the first ones) whose mean the results above are
};

// The targets the stages calibrate that the final tests miss by more than their tolerance, one
// "quantity value (error, tolerance)" each: elastic E and nu; strength ft, G_F, fc; ductility D0.5.
// A test absent from the final ones is not checked.
std::vector<std::string> targets_missed(const std::vector<std::string>& stages, const CalibrationTargets& targets,
                                        const CalibrationConfig& tolerances, const std::optional<Measured>& elastic,
                                        const std::optional<Measured>& compression,
                                        const std::optional<Measured>& tension);

// One line per evaluation (stage, parameters, result, error, time), for the progress on stderr.
using CalibrationLog = std::function<void(const std::string&)>;

// Runs the stages of c.calibration.stages on `evaluator`. Throws InputError when a target is out of
// the reach of the bounds (the message gives the range reached), RunError for a response that is not
// monotone; when the run cap is reached it returns the best point with converged = false.
CalibrationOutcome calibrate(Evaluator& evaluator, const CalibrationTargets& targets, const CalibrationLog& log);

}  // namespace cdem
