// One evaluation of an interaction (cohesive link, broken link or contact) over one time step:
// the pure function that both the solver and `cdem law` call. MODEL.md sections 1.1-1.7.
#pragma once
#include "laws/cohesive_normal.hpp"
#include "laws/interaction.hpp"
#include "laws/rolling.hpp"
#include "laws/shear.hpp"

namespace cdem {

// Geometry of the pair at t, with the normal of the previous evaluation.
struct PairGeometry {
  double distance;   // D
  Vec3 normal;       // n, from a to b
  Vec3 normal_old;   // n at the previous step (n itself at the first evaluation)
  double branch_a;   // ra = Ra + (D - Ra - Rb)/2: a's centre to the contact point (MODEL.md 1.1)
  double branch_b;   // rb = Rb + (D - Ra - Rb)/2, so that ra + rb = D
  Vec3 spin;         // rotation of the contact frame over the step (shear.hpp frame_spin)
};

inline PairGeometry pair_geometry(const PairKinematics& k, const InteractionHistory& h) {
  const Vec3 branch = k.position_b - k.position_a;
  const double distance = norm(branch);
  const Vec3 normal = branch / distance;
  const double half_gap = 0.5 * (distance - k.radius_a - k.radius_b);
  const Vec3 normal_old = norm2(h.normal) > 0 ? h.normal : normal;
  const double twist = twist_angle(k.angular_velocity_a, k.angular_velocity_b, normal, k.dt);
  return {distance, normal, normal_old, k.radius_a + half_gap, k.radius_b + half_gap,
          frame_spin(normal_old, normal, twist)};
}

// The stored shear force carried to the new plane plus the elastic increment -Ks dUs.
inline Vec3 trial_shear_force(const PairKinematics& k, const PairGeometry& g, double shear_stiffness,
                              const Vec3& shear_force) {
  const Vec3 carried = carry_with_spin(shear_force, g.spin);
  const Vec3 increment = shear_increment(k.velocity_a, k.velocity_b, k.angular_velocity_a,
                                         k.angular_velocity_b, g.normal, g.branch_a, g.branch_b, k.dt);
  return tangential(carried - shear_stiffness * increment, g.normal);
}

// Advances theta_r and theta_p by one step and returns the MTL moment Mr (Eqs. 5-9).
inline Vec3 advance_rolling(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                            const LawSettings& s, InteractionHistory& h) {
  Vec3 total = h.rolling_angle;
  Vec3 plastic = h.plastic_rolling_angle;
  if (s.carry_rolling_frame) {
    total = carry_with_spin(total, g.spin);
    plastic = carry_with_spin(plastic, g.spin);
  }
  total += rolling_increment(g.normal_old, g.normal, g.branch_a, g.branch_b, k.angular_velocity_a,
                             k.angular_velocity_b, k.dt);
  const RollingResult r = rolling_moment(tangential(total, g.normal), tangential(plastic, g.normal),
                                         c.rolling_stiffness, c.plastic_moment);
  h.rolling_angle = total;
  h.plastic_rolling_angle = r.plastic_rolling_angle;
  return r.moment;
}

inline void reset_friction_history(InteractionHistory& h) {
  h.shear_force = {};
  h.rolling_angle = {};
  h.plastic_rolling_angle = {};
}

// Force F = Fn n + Fs on b at the contact point, -F on a, and the MTL moment (+M on b, -M on a).
inline PairActions pair_actions(const PairGeometry& g, double normal_force, const Vec3& shear_force,
                                const Vec3& moment) {
  PairActions out;
  out.normal_force = normal_force;
  out.force_b = normal_force * g.normal + shear_force;
  const Vec3 n_cross_fs = cross(g.normal, shear_force);  // n x F = n x Fs
  out.torque_a = -g.branch_a * n_cross_fs - moment;      // ra n x (-F) - Mr
  out.torque_b = -g.branch_b * n_cross_fs + moment;      // (-rb n) x F + Mr
  out.rolling_moment = moment;
  return out;
}

// Compression and Coulomb friction about a reference distance, the law of a broken link
// (reference D_init, MODEL.md 1.5) and of a contact (reference Ra + Rb, MODEL.md 1.6).
// CHOICE: while the pair carries no compression its shear force and MTL state are zero, so a
// crack that closes again starts from a fresh frictional state, as a new contact would.
inline PairActions frictional_law(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                                  const LawSettings& s, InteractionHistory& h) {
  const double overlap = c.initial_distance - g.distance;
  if (overlap <= 0) {
    reset_friction_history(h);
    return pair_actions(g, 0.0, {}, {});
  }
  const double normal_force = c.normal_stiffness * overlap;
  h.shear_force = cap_shear_force(trial_shear_force(k, g, c.shear_stiffness, h.shear_force),
                                  normal_force * s.tan_friction_contact);
  const Vec3 moment = s.mtl_enabled ? advance_rolling(k, g, c, s, h) : Vec3{};
  return pair_actions(g, normal_force, h.shear_force, moment);
}

// Intact or damaged cohesive link: normal law of 1.4, Mohr-Coulomb f1 of 1.5, MTL of 1.7.
// A tensile (delta >= delta_max) or shear (f1 > 0) failure turns it into a broken link in the
// same step, whose actions are those of the broken state with a reset MTL (MODEL.md 1.5).
inline PairActions cohesive_law(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                                const LawSettings& s, InteractionHistory& h) {
  const double tensile_force = s.tension_cutoff * c.interaction_area;
  const CohesiveNormalResult normal = cohesive_normal_force(g.distance - c.initial_distance, h.max_opening,
                                                            c.normal_stiffness, tensile_force, s.softening);
  const Vec3 shear_force = trial_shear_force(k, g, c.shear_stiffness, h.shear_force);
  FailureMode failure = FailureMode::none;
  if (normal.broken) {
    failure = FailureMode::tensile;
  } else {  // f1 = |Fs| - Fn tan(Phi_i) - Sint C0 > 0, compared squared to spare a square root
    const double strength = normal.normal_force * s.tan_friction_cohesive + c.interaction_area * s.cohesion;
    if (strength < 0 || norm2(shear_force) > strength * strength) failure = FailureMode::shear;
  }
  if (failure != FailureMode::none) {
    h.state = InteractionState::broken;
    h.failure = failure;
    h.max_opening = normal.max_opening;
    h.rolling_angle = {};
    h.plastic_rolling_angle = {};
    const double overlap = c.initial_distance - g.distance;
    const double normal_force = overlap > 0 ? c.normal_stiffness * overlap : 0.0;
    h.shear_force = cap_shear_force(shear_force, normal_force * s.tan_friction_contact);
    PairActions out = pair_actions(g, normal_force, h.shear_force, {});
    out.broke_now = true;
    return out;
  }
  h.max_opening = normal.max_opening;
  h.state = normal.damaged ? InteractionState::damaged : InteractionState::intact;
  h.shear_force = shear_force;
  const Vec3 moment = s.mtl_enabled ? advance_rolling(k, g, c, s, h) : Vec3{};
  return pair_actions(g, normal.normal_force, shear_force, moment);
}

// A pair that was never linked: a contact exists while D <= Ra + Rb (lambda = 1). In the step that
// creates it there is no shear or rolling increment (the pair was apart at the start of the step).
inline PairActions contact_law(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                               const LawSettings& s, InteractionHistory& h) {
  if (g.distance > k.radius_a + k.radius_b) {
    h = InteractionHistory{};
    return pair_actions(g, 0.0, {}, {});
  }
  if (h.state != InteractionState::contact) {
    h = InteractionHistory{};
    h.state = InteractionState::contact;
    h.normal = g.normal;
    return pair_actions(g, c.normal_stiffness * (c.initial_distance - g.distance), {}, {});
  }
  return frictional_law(k, g, c, s, h);
}

// Evaluates the interaction in its current state and updates its history (the normal included).
inline PairActions evaluate_interaction(const PairKinematics& k, const InteractionConstants& c,
                                        const LawSettings& s, InteractionHistory& h) {
  const PairGeometry g = pair_geometry(k, h);
  PairActions out;
  switch (h.state) {
    case InteractionState::intact:
    case InteractionState::damaged: out = cohesive_law(k, g, c, s, h); break;
    case InteractionState::broken: out = frictional_law(k, g, c, s, h); break;
    case InteractionState::contact:
    case InteractionState::none: out = contact_law(k, g, c, s, h); break;
  }
  if (h.state != InteractionState::none) h.normal = g.normal;
  return out;
}

}  // namespace cdem
