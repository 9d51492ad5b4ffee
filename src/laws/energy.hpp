// Recoverable elastic energy held by one interaction, for energy checks and the quasi-static ratio.
#pragma once
#include "laws/cohesive_normal.hpp"
#include "laws/interaction.hpp"

namespace cdem {

// Normal: 1/2 Fn (D_ref - D) on the current (secant) branch; shear: |Fs|^2 / (2 Ks); MTL: |Mr|^2 / Kr,
// the stored energy Kr |theta_r|^2 of equal spheres, whose rolling angle is half the relative
// rotation (MODEL.md 1.7). The MTL of unequal spheres has no potential: this is then an estimate.
inline double interaction_elastic_energy(double distance, const InteractionConstants& c, const LawSettings& s,
                                         const InteractionHistory& h) {
  double normal_force = 0;
  const double delta = distance - c.initial_distance;
  switch (h.state) {
    case InteractionState::intact:
    case InteractionState::damaged:
      normal_force = cohesive_normal_force(delta, h.max_opening, c.normal_stiffness,
                                           s.tension_cutoff * c.interaction_area, s.softening)
                         .normal_force;
      break;
    case InteractionState::broken:
    case InteractionState::contact: normal_force = delta < 0 ? -c.normal_stiffness * delta : 0.0; break;
    case InteractionState::none: return 0.0;
  }
  double energy = -0.5 * normal_force * delta;
  if (c.shear_stiffness > 0) energy += 0.5 * norm2(h.shear_force) / c.shear_stiffness;
  if (s.mtl_enabled && c.rolling_stiffness > 0) {
    const Vec3 elastic = tangential(h.rolling_angle, h.normal) - h.plastic_rolling_angle;
    energy += c.rolling_stiffness * norm2(elastic);
  }
  return energy;
}

}  // namespace cdem
