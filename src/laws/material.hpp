// The local parameters of the concrete model (docs/model.md 1.3-1.7), in SI units, angles in degrees.
// The defaults are the paper's C50 set with the MTL (Table 5, beta_r = eta = 5).
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/enum_names.hpp"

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

// How a link's softening zeta follows its size (docs/model.md 1.4, "Softening regularised by fracture
// energy", an extension of the paper).
enum class SofteningRegularisation : std::uint8_t {
  none,             // the paper: one zeta for every link, so the energy per crack area grows with D_init
  fracture_energy,  // crack band: 1 + zeta_link = (1 + zeta) l_ref / D_init, the same energy per crack area
};
template <>
struct EnumNames<SofteningRegularisation> {
  static constexpr std::array<std::string_view, 2> names = {"none", "fracture_energy"};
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
  SofteningRegularisation softening_regularisation = SofteningRegularisation::none;
  // l_ref, m: the link length at which a regularised link softens with zeta itself (the mean D_init of
  // the reference prism at 4 tetrahedra per width, 0.0149 m; docs/model.md 1.4).
  double softening_reference_length = 0.015;
  double friction_angle_cohesive = 30;   // Phi_i, degrees
  double friction_angle_contact = 30;    // Phi_c, degrees
  MomentTransferLaw mtl;
};

}  // namespace cdem
