// Constants of an interaction from the macroscopic E, nu and the local parameters.
#pragma once
#include <algorithm>
#include <numbers>

#include "laws/interaction.hpp"
#include "laws/material.hpp"

namespace cdem {

StiffnessRule stiffness_rule(const Material& material);

// Eqs. 2, 10-12 (Hentz et al. 2004; Omar & Daudeville 2026). reference_distance is D_init for a
// link and Ra + Rb for a contact (CHOICE of docs/model.md 1.3 and 1.7). T: double, or the lanes of
// core/lanes.hpp: one formula in one order for every caller, so that all get the same bits. It
// divides once, because the solver runs it for every link at every step.
template <class T>
InteractionConstantsOf<T> interaction_constants(const T& radius_a, const T& radius_b, const T& reference_distance,
                                                const StiffnessRule& k) {
  using std::min;
  const T r = min(radius_a, radius_b);
  const T per_distance = 1.0 / reference_distance;
  InteractionConstantsOf<T> c;
  c.interaction_area = std::numbers::pi * r * r;  // Sint = pi min(Ra,Rb)^2
  c.initial_distance = reference_distance;
  // Eq. 2: Kn = (E Sint / D_init) (1 + alpha) / (beta (1 + nu) + gamma (1 - alpha nu)), Ks = Kn (1 - alpha nu)/(1 + nu)
  c.normal_stiffness = k.normal_modulus * c.interaction_area * per_distance;
  c.shear_stiffness = c.normal_stiffness * k.shear_ratio;
  const T quarter_area_r = 0.25 * c.interaction_area * r;                // I / r, I = pi r^4 / 4 (Eqs. 10-11)
  c.rolling_stiffness = k.rolling_factor * (quarter_area_r * r) * per_distance;  // Eq. 11: beta_r E I / D_init
  c.plastic_moment = k.plastic_factor * quarter_area_r;                 // Eq. 12: eta T I / r
  return c;
}

inline InteractionConstants interaction_constants(double radius_a, double radius_b, double reference_distance,
                                                  const Material& material) {
  return interaction_constants<double>(radius_a, radius_b, reference_distance, stiffness_rule(material));
}

// The per-material settings of the laws (strength, softening, friction, MTL switches, stiffnesses).
LawSettings law_settings(const Material& material);

// Ks/Kn of Eq. 2; negative when nu >= 1/alpha (no valid stiffness).
double shear_to_normal_ratio(const MicroMacro& mm, double poisson_ratio);

// The inverse reading of Eq. 2 (docs/model.md 1.3, structural check): nu(kappa) = (1 - kappa)/(alpha + kappa).
double poisson_ratio_from_stiffness_ratio(const MicroMacro& mm, double kappa);

}  // namespace cdem
