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
// core/lanes.hpp. The operations are those of one formula in one order, so that every caller gets
// the same bits.
template <class T>
InteractionConstantsOf<T> interaction_constants(const T& radius_a, const T& radius_b, const T& reference_distance,
                                                const StiffnessRule& k) {
  using std::min;
  const double pi = std::numbers::pi;
  const T r = min(radius_a, radius_b);
  InteractionConstantsOf<T> c;
  c.interaction_area = pi * r * r;  // Sint = pi min(Ra,Rb)^2
  c.initial_distance = reference_distance;
  // Eq. 2: Kn = (E Sint / D_init) (1 + alpha) / (beta (1 + nu) + gamma (1 - alpha nu)), Ks = Kn (1 - alpha nu)/(1 + nu)
  c.normal_stiffness = k.young_modulus * c.interaction_area / reference_distance * k.normal_factor / k.normal_divisor;
  c.shear_stiffness = c.normal_stiffness * k.shear_ratio;
  const T inertia = pi * r * r * r * r / 4.0;                             // I of the equivalent beam, Eq. 10-11
  c.rolling_stiffness = k.rolling_factor * inertia / reference_distance;  // Eq. 11
  c.plastic_moment = k.plastic_factor * inertia / r;                      // Eq. 12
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
