// The identification of the micro-macro coefficients alpha, beta, gamma of Eq. 2 from elastic tests
// run with Kn = E Sint / D_init and Ks = kappa Kn (the paper's Fig. 8; Hentz et al. 2004, Liao et
// al. 1997): nu(kappa) = (1 - kappa) / (alpha + kappa) and E_num / E = (beta + gamma kappa) / (alpha + kappa).
#pragma once
#include <vector>

#include "laws/material.hpp"

namespace cdem {

struct StiffnessRatioPoint {
  double stiffness_ratio = 0;  // kappa = Ks / Kn
  double young_modulus = 0;    // measured, Pa
  double poisson_ratio = 0;    // measured
};

struct MicroMacroFit {
  MicroMacro coefficients;
  double rms_poisson = 0;  // root mean square of nu - nu_fit over the points
  double rms_modulus = 0;  // of (E - E_fit) / E_input
};

// alpha from nu(kappa) in the linear form alpha nu = 1 - kappa - kappa nu (least squares), then beta
// and gamma from E(kappa) / E_input (alpha + kappa) = beta + gamma kappa (least squares). Throws
// InputError with fewer than 3 points, fewer than 2 distinct kappa, or a fit that gives alpha <= 0.
MicroMacroFit fit_micro_macro(const std::vector<StiffnessRatioPoint>& points, double input_modulus);

// The largest Poisson's ratio a fit can reach with Ks >= 0 (kappa = 0): 1 / alpha; and the ratio at
// kappa = 1: 0. Eq. 2 can give any nu in [0, 1/alpha).
double max_poisson_ratio(const MicroMacro& m);

}  // namespace cdem
