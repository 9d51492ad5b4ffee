// The local parameters of the concrete model (docs/model.md 1.3-1.7), in SI units, angles in degrees.
// The defaults are the paper's C50 set with the MTL (Table 5, beta_r = eta = 5).
#pragma once
#include <optional>
#include <string>

namespace cdem {

// Micro-macro coefficients of Eq. 2 (alpha, beta, gamma); they belong to the packing.
struct MicroMacro {
  double alpha = 4.4;
  double beta = 3.34;
  double gamma = 4.57;
};

// Eq. 4 (base model) and the Table 4 caption (with the MTL).
constexpr MicroMacro paper_micro_macro(bool mtl_enabled) {
  return mtl_enabled ? MicroMacro{4.4, 3.34, 4.57} : MicroMacro{4.24, 3.4524, 5.04};
}

// How the total rolling vector theta_r (and theta_p) follow the contact frame (docs/model.md Eq. 7).
enum class RollingFrame {
  carried,        // CHOICE: rotated with the frame like Fs, then projected (recommended)
  paper_literal,  // only projected, as the paper writes Eq. 7
};

struct MomentTransferLaw {
  bool enabled = true;
  double beta_r = 5;  // rolling stiffness factor, Eq. 11
  double eta = 5;     // plastic moment factor, Eq. 12
  RollingFrame frame = RollingFrame::carried;
};

struct Material {
  std::string model = "cohesive_mtl";  // the interaction model (laws/models.hpp)
  double young_modulus = 30e9;  // E, Pa (macroscopic target of Eq. 2)
  double poisson_ratio = 0.2;   // nu
  double density = 2400;        // of the concrete, kg/m^3; DEs get density / compactness
  MicroMacro micro_macro = paper_micro_macro(true);
  // kappa = Ks/Kn of the identification runs of Fig. 8: when given, Kn = E Sint / D_init and
  // Ks = kappa Kn, and Eq. 2 (alpha, beta, gamma, nu) does not set the stiffnesses.
  std::optional<double> stiffness_ratio;
  double tension_cutoff = 3.65e6;        // T, Pa
  double cohesion = 14e6;                // C0, Pa
  double softening = 13;                 // zeta, -
  double friction_angle_cohesive = 30;   // Phi_i, degrees
  double friction_angle_contact = 30;    // Phi_c, degrees
  MomentTransferLaw mtl;
};

}  // namespace cdem
