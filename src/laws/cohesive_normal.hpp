// Normal law of a cohesive link (docs/model.md 1.4; Eq. 3 f2 and Fig. 5 of the paper): linear in
// compression, linear up to the tension cut-off, linear softening of slope -Kn/zeta, secant
// (damage) unloading toward D_init, rupture at D_max = D_init + (1 + zeta) delta_e.
#pragma once
#include "core/vec3.hpp"

namespace cdem {

template <class T>
struct CohesiveNormalResultOf {
  T normal_force;       // Fn, positive in compression, N
  T max_opening;        // kappa after this evaluation, m
  MaskOf<T> broken;     // delta >= delta_max: tensile rupture
  MaskOf<T> damaged;    // kappa > delta_e after this evaluation (past the tensile peak)
};
using CohesiveNormalResult = CohesiveNormalResultOf<double>;

// Tensile peak elongation delta_e = T Sint / Kn, where f2 = -Fn - Sint T = 0.
template <class T>
inline T tensile_peak_opening(const T& tensile_force, const T& normal_stiffness) {
  return tensile_force / normal_stiffness;
}

// delta = D - D_init (> 0: opening); kappa: the largest delta reached so far. The cases are
// selected, the first one last (T: double, or eight links at once); the softening slope is only
// computed where some link is past the peak (a division the intact links are spared).
template <class T>
inline CohesiveNormalResultOf<T> cohesive_normal_force(const T& delta, const T& kappa, const T& normal_stiffness,
                                                       const T& tensile_force, const T& softening) {
  const T kn = normal_stiffness;
  const T delta_e = tensile_peak_opening(tensile_force, kn);
  const T delta_max = (1 + softening) * delta_e;
  const auto compression = delta <= 0;                       // Kn (CHOICE: crack closure)
  const auto broken = !compression && delta >= delta_max;
  const auto envelope = delta >= kappa && delta >= delta_e;  // on the softening envelope: damage grows
  const auto undamaged = kappa <= delta_e;  // never past the peak: elastic
  // Below the envelope: Kn, or the secant Kn2 toward D_init once past the peak.
  CohesiveNormalResultOf<T> out{-kn * delta, select(delta > kappa, delta, kappa), broken, !undamaged};
  if (any_of(envelope || !undamaged)) {
    const T slope = kn / softening;  // -Kn/zeta: the softening slope
    const T kn2 = slope * (delta_max - kappa) / kappa;  // secant stiffness Kn2
    out.normal_force = select(undamaged, out.normal_force, -kn2 * delta);
    out.normal_force = select(envelope, -slope * (delta_max - delta), out.normal_force);
    out.max_opening = select(envelope, delta, out.max_opening);
    out.damaged = (envelope && delta > delta_e) || (!envelope && out.damaged);
  }
  out.normal_force = select(broken, T(0.0), out.normal_force);
  out.max_opening = select(broken, delta, out.max_opening);
  out.damaged = broken || out.damaged;
  out.normal_force = select(compression, -kn * delta, out.normal_force);
  out.max_opening = select(compression, kappa, out.max_opening);
  out.damaged = (compression && kappa > delta_e) || (!compression && out.damaged);
  return out;
}

// 1 - Kn2/Kn: 0 while undamaged, 1 at rupture.
inline double cohesive_damage(double kappa, double normal_stiffness, double tensile_force, double softening) {
  const double delta_e = tensile_peak_opening(tensile_force, normal_stiffness);
  if (kappa <= delta_e) return 0.0;
  const double delta_max = (1 + softening) * delta_e;
  if (kappa >= delta_max) return 1.0;
  return 1.0 - (delta_max - kappa) / (softening * kappa);
}

}  // namespace cdem
