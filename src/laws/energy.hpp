// Recoverable elastic energy held by one interaction, for energy checks and the quasi-static ratio.
#pragma once
#include <algorithm>

#include "laws/cohesive_normal.hpp"
#include "laws/interaction.hpp"
#include "laws/softening.hpp"

namespace cdem {

// Normal: 1/2 Fn (D_ref - D) on the current (secant) branch; shear: |Fs|^2 / (2 Ks); MTL: |Mr|^2 / Kr,
// the stored energy Kr |theta_e|^2 (in the contact plane) of equal spheres, whose rolling angle is half the relative
// rotation (docs/model.md 1.7). The MTL of unequal spheres has no potential: this is then an estimate.
// branch: from a's centre to b's.
inline double interaction_elastic_energy(const Vec3& branch, const InteractionConstants& c, const LawSettings& s,
                                         const InteractionHistory& h) {
  double normal_force = 0;
  const double distance = norm(branch);
  const double delta = distance - c.initial_distance;
  switch (h.state) {
    case InteractionState::intact:
    case InteractionState::damaged:
      normal_force = cohesive_normal_force(delta, h.max_opening, c.normal_stiffness,
                                           s.tension_cutoff * c.interaction_area, link_softening(c.initial_distance, s))
                         .normal_force;
      break;
    case InteractionState::broken:
    case InteractionState::contact: normal_force = delta < 0 ? -c.normal_stiffness * delta : 0.0; break;
    case InteractionState::none: return 0.0;
  }
  double energy = -0.5 * normal_force * delta;
  if (c.shear_stiffness > 0) energy += 0.5 * norm2(h.shear_force) / c.shear_stiffness;
  if (s.mtl_enabled && c.rolling_stiffness > 0) {
    energy += c.rolling_stiffness * norm2(tangential(h.elastic_rolling_angle, branch / distance));
  }
  return energy;
}

// The energy the normal law of a cohesive link has dissipated (docs/model.md 1.4): the work done on it up
// to its largest opening kappa, less what its secant unloading would give back. delta_e = T Sint / Kn,
// delta_max = (1 + zeta) delta_e:
//   intact (kappa <= delta_e)                 0;
//   damaged, W(kappa) - Kn2 kappa^2 / 2        W(kappa) = Fmax delta_e / 2 + (Kn/zeta) [delta_max (kappa - delta_e)
//                                              - (kappa^2 - delta_e^2) / 2], Kn2 = (Kn/zeta)(delta_max - kappa)/kappa;
//   broken in tension                          Fmax delta_max / 2, the whole triangle;
//   broken in shear                            W(kappa at the break), Kn kappa^2 / 2 below the peak:
//                                              the normal energy it held is lost with it (not its shear energy).
// Contacts and never-linked pairs dissipate nothing here (their friction is not counted).
inline double normal_dissipated_energy(const InteractionConstants& c, const LawSettings& s, const InteractionHistory& h) {
  if (h.state == InteractionState::none || h.state == InteractionState::contact) return 0.0;
  const double kn = c.normal_stiffness, f_max = s.tension_cutoff * c.interaction_area;
  const double zeta = link_softening(c.initial_distance, s);
  const double d_e = f_max / kn, d_max = (1 + zeta) * d_e;
  if (h.state == InteractionState::broken && h.failure == FailureMode::tensile) return 0.5 * f_max * d_max;
  const double kappa = std::clamp(h.max_opening, 0.0, d_max);
  const bool broken = h.state == InteractionState::broken;  // in shear: what it stored is lost with it
  if (!(kappa > d_e)) return broken ? 0.5 * kn * kappa * kappa : 0.0;
  const double loading = 0.5 * f_max * d_e + kn / zeta * (d_max * (kappa - d_e) - 0.5 * (kappa * kappa - d_e * d_e));
  if (broken) return loading;
  const double secant = kn / zeta * (d_max - kappa) / kappa;
  return loading - 0.5 * secant * kappa * kappa;
}

}  // namespace cdem
