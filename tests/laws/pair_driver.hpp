// Drives ONE pair of spheres kinematically through the interaction law, with no solver.
// Sphere a starts at the origin, b on +x at Ra + Rb + gap. Each step applies translation
// increments du and rotation increments dtheta, then evaluates the law at the NEW positions with
// the mid-step velocities du/dt and dtheta/dt that produced them: this is how the leapfrog solver
// calls evaluate_interaction (positions at t, velocities of the step that led there).
#pragma once

#include <cmath>
#include <utility>

#include "laws/energy.hpp"
#include "laws/cohesive_mtl_law.hpp"
#include "laws/material.hpp"
#include "laws/stiffness.hpp"

namespace cdem::lawtest {

// The "equal 6 mm spheres" of docs/model.md 1.8 are spheres of RADIUS 6 mm (see test_stiffness.cpp).
constexpr double kRadius = 6e-3;
// A packing gap: a link is stress-free at D_init = Ra + Rb + gap, not at Ra + Rb (pitfall 3).
constexpr double kGap = 0.2e-3;

// v rotated by the rotation vector w (angle |w| about w/|w|), Rodrigues' formula.
inline Vec3 rotate(const Vec3& v, const Vec3& w) {
  const double angle = norm(w);
  if (angle == 0) return v;
  const Vec3 k = w / angle;
  return v * std::cos(angle) + cross(k, v) * std::sin(angle) + k * (dot(k, v) * (1 - std::cos(angle)));
}

struct PairDriver {
  InteractionConstants constants;
  LawSettings settings;
  InteractionHistory history;
  double radius_a = 0, radius_b = 0;
  Vec3 position_a, position_b;
  double dt = 1e-6;
  bool swapped = false;  // evaluate the pair as (b, a): same motion, roles of the spheres exchanged
  PairActions actions;   // of the last evaluation, in the order it was evaluated
  double work = 0;       // work done BY the driver on the two spheres since creation (trapezoid rule)
  double orbit_radius = 0;  // see orbit_b

  // Actions on the spheres in the driver's labelling, whichever order the law saw.
  Vec3 force_on_a() const { return swapped ? actions.force_b : -actions.force_b; }
  Vec3 force_on_b() const { return swapped ? -actions.force_b : actions.force_b; }
  Vec3 torque_on_a() const { return swapped ? actions.torque_b : actions.torque_a; }
  Vec3 torque_on_b() const { return swapped ? actions.torque_a : actions.torque_b; }
  Vec3 moment_on_b() const { return swapped ? -actions.rolling_moment : actions.rolling_moment; }
  // Fs on b in the driver's labelling: the tangential part of the force on b.
  Vec3 shear_on_b() const { return tangential(force_on_b(), normal()); }

  double distance() const { return norm(position_b - position_a); }
  double opening() const { return distance() - constants.initial_distance; }  // delta = D - D_init
  Vec3 normal() const { return (position_b - position_a) / distance(); }        // from a to b
  double peak_tension() const { return settings.tension_cutoff * constants.interaction_area; }  // T Sint
  double peak_opening() const { return peak_tension() / constants.normal_stiffness; }         // delta_e
  double rupture_opening() const { return (1 + settings.softening) * peak_opening(); }        // delta_max
  double yield_rolling_angle() const { return constants.plastic_moment / constants.rolling_stiffness; }

  const PairActions& move(const Vec3& du_a, const Vec3& du_b, const Vec3& dtheta_a, const Vec3& dtheta_b) {
    orbit_radius = 0;
    const Vec3 fa0 = force_on_a(), fb0 = force_on_b(), ta0 = torque_on_a(), tb0 = torque_on_b();
    position_a += du_a;
    position_b += du_b;
    PairKinematics k;
    k.position_a = position_a;
    k.position_b = position_b;
    k.radius_a = radius_a;
    k.radius_b = radius_b;
    k.velocity_a = du_a / dt;
    k.velocity_b = du_b / dt;
    k.angular_velocity_a = dtheta_a / dt;
    k.angular_velocity_b = dtheta_b / dt;
    k.dt = dt;
    if (swapped) {
      std::swap(k.position_a, k.position_b);
      std::swap(k.radius_a, k.radius_b);
      std::swap(k.velocity_a, k.velocity_b);
      std::swap(k.angular_velocity_a, k.angular_velocity_b);
    }
    actions = evaluate_interaction(k, constants, settings, history);
    // The driver holds the spheres against the interaction: it applies minus its actions.
    work -= 0.5 * (dot(fa0 + force_on_a(), du_a) + dot(fb0 + force_on_b(), du_b) +
                   dot(ta0 + torque_on_a(), dtheta_a) + dot(tb0 + torque_on_b(), dtheta_b));
    return actions;
  }
  const PairActions& step(const Vec3& du_b, const Vec3& dtheta_a = {}, const Vec3& dtheta_b = {}) {
    return move({}, du_b, dtheta_a, dtheta_b);
  }
  const PairActions& move_b_to(const Vec3& target, const Vec3& dtheta_a = {}, const Vec3& dtheta_b = {}) {
    return move({}, target - position_b, dtheta_a, dtheta_b);
  }
  // b travels on the circle of radius D about a (which sits at the origin) in the xy plane: the
  // distance, hence the normal force, stays fixed while b slides tangentially by about D dphi.
  // The radius is that of the first orbit step since the last other motion, so that rounding in
  // the rotation cannot make D drift over thousands of steps.
  const PairActions& orbit_b(double dphi) {
    const double radius = orbit_radius > 0 ? orbit_radius : distance();
    const Vec3 target = rotate(position_b, {0, 0, dphi});
    move_b_to(target * (radius / norm(target)));
    orbit_radius = radius;
    return actions;
  }
  // Rigid motion of the pair: both centres rotate by w about `centre` and both spheres spin by w.
  const PairActions& rigid_rotation(const Vec3& centre, const Vec3& w) {
    const Vec3 du_a = centre + rotate(position_a - centre, w) - position_a;
    const Vec3 du_b = centre + rotate(position_b - centre, w) - position_b;
    return move(du_a, du_b, w, w);
  }
  double elastic_energy() const { return interaction_elastic_energy(position_b - position_a, constants, settings, history); }
};

// A cohesive link created at t = 0, stress-free at D_init = Ra + Rb + gap.
// Distinct friction angles (Phi_i = 30, Phi_c = 20 degrees), so that a test can tell which one acts.
inline Material distinct_friction_material() {
  Material m;
  m.friction_angle_cohesive = 30;
  m.friction_angle_contact = 20;
  return m;
}

inline PairDriver cohesive_pair(double ra, double rb, double gap = kGap, const Material& m = Material{}) {
  PairDriver p;
  p.radius_a = ra;
  p.radius_b = rb;
  p.position_b = {ra + rb + gap, 0, 0};
  p.constants = interaction_constants(ra, rb, ra + rb + gap, m);
  p.settings = law_settings(m);
  p.history.state = InteractionState::intact;
  return p;
}

// A never-linked pair (state none) at surface gap `gap`; contact constants use D_ref = Ra + Rb.
inline PairDriver contact_pair(double ra, double rb, double gap, const Material& m = Material{}) {
  PairDriver p;
  p.radius_a = ra;
  p.radius_b = rb;
  p.position_b = {ra + rb + gap, 0, 0};
  p.constants = interaction_constants(ra, rb, ra + rb, m);
  p.settings = law_settings(m);
  return p;
}

// Relative closeness of two vectors, |a - b| / scale.
inline double relative_gap(const Vec3& a, const Vec3& b, double scale) { return norm(a - b) / scale; }

}  // namespace cdem::lawtest
