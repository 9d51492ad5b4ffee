// Constants of an interaction from the macroscopic E, nu and the local parameters.
#pragma once
#include "laws/interaction.hpp"
#include "laws/material.hpp"

namespace cdem {

// Eqs. 2, 10-12 (Hentz et al. 2004; Omar & Daudeville 2026). reference_distance is D_init for a
// link and Ra + Rb for a contact (CHOICE of docs/model.md 1.3 and 1.7).
InteractionConstants interaction_constants(double radius_a, double radius_b, double reference_distance,
                                           const Material& material);

// The per-material settings of the laws (strength, softening, friction, MTL switches).
LawSettings law_settings(const Material& material);

// Ks/Kn of Eq. 2; negative when nu >= 1/alpha (no valid stiffness).
double shear_to_normal_ratio(const MicroMacro& mm, double poisson_ratio);

// The inverse reading of Eq. 2 (docs/model.md 1.3, structural check): nu(kappa) = (1 - kappa)/(alpha + kappa).
double poisson_ratio_from_stiffness_ratio(const MicroMacro& mm, double kappa);

}  // namespace cdem
