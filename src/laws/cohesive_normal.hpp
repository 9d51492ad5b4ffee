// Normal law of a cohesive link (MODEL.md 1.4; Eq. 3 f2 and Fig. 5 of the paper): linear in
// compression, linear up to the tension cut-off, linear softening of slope -Kn/zeta, secant
// (damage) unloading toward D_init, rupture at D_max = D_init + (1 + zeta) delta_e.
#pragma once

namespace cdem {

struct CohesiveNormalResult {
  double normal_force;  // Fn, positive in compression, N
  double max_opening;   // kappa after this evaluation, m
  bool broken;          // delta >= delta_max: tensile rupture
  bool damaged;         // kappa > delta_e after this evaluation (past the tensile peak)
};

// Tensile peak elongation delta_e = T Sint / Kn, where f2 = -Fn - Sint T = 0.
inline double tensile_peak_opening(double tensile_force, double normal_stiffness) {
  return tensile_force / normal_stiffness;
}

// delta = D - D_init (> 0: opening); kappa: the largest delta reached so far.
inline CohesiveNormalResult cohesive_normal_force(double delta, double kappa, double normal_stiffness,
                                                  double tensile_force, double softening) {
  const double kn = normal_stiffness;
  const double delta_e = tensile_peak_opening(tensile_force, kn);
  if (delta <= 0) return {-kn * delta, kappa, false, kappa > delta_e};  // compression: Kn (CHOICE: crack closure)
  const double delta_max = (1 + softening) * delta_e;
  if (delta >= delta_max) return {0.0, delta, true, true};
  if (delta >= kappa && delta >= delta_e)  // on the softening envelope: damage grows
    return {-(kn / softening) * (delta_max - delta), delta, false, delta > delta_e};
  const double new_kappa = delta > kappa ? delta : kappa;
  if (kappa <= delta_e) return {-kn * delta, new_kappa, false, false};  // never past the peak: elastic
  const double kn2 = (kn / softening) * (delta_max - kappa) / kappa;  // secant stiffness Kn2
  return {-kn2 * delta, new_kappa, false, true};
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
