#include "laws/stiffness.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace cdem {

double shear_to_normal_ratio(const MicroMacro& mm, double nu) { return (1 - mm.alpha * nu) / (1 + nu); }

double poisson_ratio_from_stiffness_ratio(const MicroMacro& mm, double kappa) {
  return (1 - kappa) / (mm.alpha + kappa);
}

InteractionConstants interaction_constants(double radius_a, double radius_b, double reference_distance,
                                           const Material& m) {
  const double pi = std::numbers::pi;
  const double r = std::min(radius_a, radius_b);
  const double nu = m.poisson_ratio;
  const MicroMacro& mm = m.micro_macro;
  InteractionConstants c;
  c.interaction_area = pi * r * r;  // Sint = pi min(Ra,Rb)^2
  c.initial_distance = reference_distance;
  if (m.stiffness_ratio) {  // Fig. 8's identification runs
    c.normal_stiffness = m.young_modulus * c.interaction_area / reference_distance;
    c.shear_stiffness = c.normal_stiffness * *m.stiffness_ratio;
  } else {
    // Eq. 2: Kn = (E Sint / D_init) (1 + alpha) / (beta (1 + nu) + gamma (1 - alpha nu)), Ks = Kn (1 - alpha nu)/(1 + nu)
    c.normal_stiffness = m.young_modulus * c.interaction_area / reference_distance * (1 + mm.alpha) /
                         (mm.beta * (1 + nu) + mm.gamma * (1 - mm.alpha * nu));
    c.shear_stiffness = c.normal_stiffness * shear_to_normal_ratio(mm, nu);
  }
  const double inertia = pi * r * r * r * r / 4;  // I of the equivalent beam, Eq. 10-11
  c.rolling_stiffness = m.mtl.beta_r * m.young_modulus * inertia / reference_distance;  // Eq. 11
  c.plastic_moment = m.mtl.eta * m.tension_cutoff * inertia / r;                        // Eq. 12
  return c;
}

LawSettings law_settings(const Material& m) {
  const double deg = std::numbers::pi / 180;
  LawSettings s;
  s.tension_cutoff = m.tension_cutoff;
  s.cohesion = m.cohesion;
  s.softening = m.softening;
  s.tan_friction_cohesive = std::tan(m.friction_angle_cohesive * deg);
  s.tan_friction_contact = std::tan(m.friction_angle_contact * deg);
  s.mtl_enabled = m.mtl.enabled;
  s.carry_rolling_frame = m.mtl.frame == RollingFrame::carried;
  return s;
}

}  // namespace cdem
