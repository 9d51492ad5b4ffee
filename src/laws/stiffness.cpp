#include "laws/stiffness.hpp"

#include <cmath>

namespace cdem {

double shear_to_normal_ratio(const MicroMacro& mm, double nu) { return (1 - mm.alpha * nu) / (1 + nu); }

double poisson_ratio_from_stiffness_ratio(const MicroMacro& mm, double kappa) {
  return (1 - kappa) / (mm.alpha + kappa);
}

StiffnessRule stiffness_rule(const Material& m) {
  const MicroMacro& mm = m.micro_macro;
  const double nu = m.poisson_ratio;
  StiffnessRule k;
  if (m.stiffness_ratio) {  // Fig. 8's identification runs: Kn = E Sint / D_init, Ks = kappa Kn
    k.normal_modulus = m.young_modulus;
    k.shear_ratio = *m.stiffness_ratio;
  } else {
    k.normal_modulus = m.young_modulus * (1 + mm.alpha) / (mm.beta * (1 + nu) + mm.gamma * (1 - mm.alpha * nu));
    k.shear_ratio = shear_to_normal_ratio(mm, nu);
  }
  k.rolling_factor = m.mtl.beta_r * m.young_modulus;
  k.plastic_factor = m.mtl.eta * m.tension_cutoff;
  return k;
}

LawSettings law_settings(const Material& m) {
  const double deg = std::numbers::pi / 180;
  LawSettings s;
  s.tension_cutoff = m.tension_cutoff;
  s.cohesion = m.cohesion;
  s.softening = m.softening;
  if (m.softening_regularisation == SofteningRegularisation::fracture_energy)
    s.softening_length = (1 + m.softening) * m.softening_reference_length;
  s.tan_friction_cohesive = std::tan(m.friction_angle_cohesive * deg);
  s.tan_friction_contact = std::tan(m.friction_angle_contact * deg);
  s.mtl_enabled = m.mtl.enabled;
  s.carry_rolling_frame = m.mtl.frame == RollingFrame::carried;
  s.stiffness = stiffness_rule(m);
  return s;
}

}  // namespace cdem
