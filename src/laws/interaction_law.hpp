// One evaluation of an interaction (cohesive link, broken link or contact) over one time step:
// the pure function that both the solver and `cdem law` call. MODEL.md sections 1.1-1.7. The
// pieces of a cohesive link that holds are templates on the number type, which the solver also
// instantiates for eight links at once (solver/law_blocks.cpp); the rest is for one interaction.
#pragma once
#include "laws/cohesive_normal.hpp"
#include "laws/interaction.hpp"
#include "laws/rolling.hpp"
#include "laws/shear.hpp"

namespace cdem {

// Geometry of the pair at t, with the normal of the previous evaluation.
template <class T>
struct PairGeometryOf {
  T distance;            // D
  Vec3Of<T> normal;      // n, from a to b
  Vec3Of<T> normal_old;  // n at the previous step (n itself at the first evaluation)
  T branch_a;            // ra = Ra + (D - Ra - Rb)/2: a's centre to the contact point (MODEL.md 1.1)
  T branch_b;            // rb = Rb + (D - Ra - Rb)/2, so that ra + rb = D
  Vec3Of<T> spin;        // rotation of the contact frame over the step (shear.hpp frame_spin)
};
using PairGeometry = PairGeometryOf<double>;

// stored_normal: n of the previous evaluation, zero before the first one.
template <class T>
inline PairGeometryOf<T> pair_geometry(const PairKinematicsOf<T>& k, const Vec3Of<T>& stored_normal) {
  const Vec3Of<T> branch = k.position_b - k.position_a;
  const T distance = norm(branch);
  const Vec3Of<T> normal = branch / distance;
  const T half_gap = 0.5 * (distance - k.radius_a - k.radius_b);
  const Vec3Of<T> normal_old = select(norm2(stored_normal) > 0, stored_normal, normal);
  const T twist = twist_angle(k.angular_velocity_a, k.angular_velocity_b, normal, k.dt);
  return {distance, normal, normal_old, k.radius_a + half_gap, k.radius_b + half_gap,
          frame_spin(normal_old, normal, twist)};
}
inline PairGeometry pair_geometry(const PairKinematics& k, const InteractionHistory& h) {
  return pair_geometry(k, h.normal);
}

// The stored shear force carried to the new plane plus the elastic increment -Ks dUs.
template <class T>
inline Vec3Of<T> trial_shear_force(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g, const T& shear_stiffness,
                                   const Vec3Of<T>& shear_force) {
  const Vec3Of<T> carried = carry_with_spin(shear_force, g.spin);
  const Vec3Of<T> increment = shear_increment(k.velocity_a, k.velocity_b, k.angular_velocity_a,
                                              k.angular_velocity_b, g.normal, g.branch_a, g.branch_b, k.dt);
  return tangential(carried - shear_stiffness * increment, g.normal);
}

// Advances theta_r and theta_p (rolling_angle, plastic_rolling_angle) by one step and returns the
// MTL moment Mr (Eqs. 5-9).
template <class T>
inline Vec3Of<T> advance_rolling(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g,
                                 const InteractionConstantsOf<T>& c, const LawSettings& s, Vec3Of<T>& rolling_angle,
                                 Vec3Of<T>& plastic_rolling_angle) {
  Vec3Of<T> total = rolling_angle;
  Vec3Of<T> plastic = plastic_rolling_angle;
  if (s.carry_rolling_frame) {
    total = carry_with_spin(total, g.spin);
    plastic = carry_with_spin(plastic, g.spin);
  }
  total += rolling_increment(g.normal_old, g.normal, g.branch_a, g.branch_b, k.angular_velocity_a,
                             k.angular_velocity_b, k.dt);
  const RollingResultOf<T> r = rolling_moment(tangential(total, g.normal), tangential(plastic, g.normal),
                                              c.rolling_stiffness, c.plastic_moment);
  rolling_angle = total;
  plastic_rolling_angle = r.plastic_rolling_angle;
  return r.moment;
}
inline Vec3 advance_rolling(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                            const LawSettings& s, InteractionHistory& h) {
  return advance_rolling(k, g, c, s, h.rolling_angle, h.plastic_rolling_angle);
}

inline void reset_friction_history(InteractionHistory& h) {
  h.shear_force = {};
  h.rolling_angle = {};
  h.plastic_rolling_angle = {};
}

// Force F = Fn n + Fs on b at the contact point, -F on a, and the MTL moment (+M on b, -M on a).
template <class T>
inline PairActionsOf<T> pair_actions(const PairGeometryOf<T>& g, const std::type_identity_t<T>& normal_force,
                                     const Vec3Of<std::type_identity_t<T>>& shear_force,
                                     const Vec3Of<std::type_identity_t<T>>& moment) {
  PairActionsOf<T> out;
  out.normal_force = normal_force;
  out.force_b = normal_force * g.normal + shear_force;
  const Vec3Of<T> n_cross_fs = cross(g.normal, shear_force);  // n x F = n x Fs
  out.torque_a = -g.branch_a * n_cross_fs - moment;           // ra n x (-F) - Mr
  out.torque_b = -g.branch_b * n_cross_fs + moment;           // (-rb n) x F + Mr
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

// The trial state of an intact or damaged cohesive link (MODEL.md 1.4-1.5): its normal law, the
// carried shear force, and whether it fails in shear. A link that fails either way breaks.
template <class T>
struct CohesiveTrialOf {
  CohesiveNormalResultOf<T> normal;
  Vec3Of<T> shear_force;
  MaskOf<T> shear_failure;  // f1 = |Fs| - Fn tan(Phi_i) - Sint C0 > 0, where not broken in tension
};
using CohesiveTrial = CohesiveTrialOf<double>;

template <class T>
inline CohesiveTrialOf<T> cohesive_trial(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g,
                                         const InteractionConstantsOf<T>& c, const LawSettings& s, const T& max_opening,
                                         const Vec3Of<T>& shear_force) {
  const T tensile_force = s.tension_cutoff * c.interaction_area;
  const CohesiveNormalResultOf<T> normal = cohesive_normal_force(g.distance - c.initial_distance, max_opening,
                                                                 c.normal_stiffness, tensile_force, s.softening);
  const Vec3Of<T> trial = trial_shear_force(k, g, c.shear_stiffness, shear_force);
  // f1 > 0 compared squared, to spare a square root; a negative strength fails whatever Fs.
  const T strength = normal.normal_force * s.tan_friction_cohesive + c.interaction_area * s.cohesion;
  return {normal, trial, !normal.broken && (strength < 0 || norm2(trial) > strength * strength)};
}

// The actions of a cohesive link that holds (the trial did not fail): Fn, Fs and the MTL moment,
// the rolling state advanced in place.
template <class T>
inline PairActionsOf<T> cohesive_actions(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g,
                                         const InteractionConstantsOf<T>& c, const LawSettings& s,
                                         const CohesiveTrialOf<T>& trial, Vec3Of<T>& rolling_angle,
                                         Vec3Of<T>& plastic_rolling_angle) {
  const Vec3Of<T> moment =
      s.mtl_enabled ? advance_rolling(k, g, c, s, rolling_angle, plastic_rolling_angle) : Vec3Of<T>{};
  return pair_actions(g, trial.normal.normal_force, trial.shear_force, moment);
}

// Intact or damaged cohesive link: normal law of 1.4, Mohr-Coulomb f1 of 1.5, MTL of 1.7.
// A tensile (delta >= delta_max) or shear (f1 > 0) failure turns it into a broken link in the
// same step, whose actions are those of the broken state with a reset MTL (MODEL.md 1.5).
inline PairActions cohesive_law(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                                const LawSettings& s, InteractionHistory& h) {
  const CohesiveTrial trial = cohesive_trial(k, g, c, s, h.max_opening, h.shear_force);
  if (trial.normal.broken || trial.shear_failure) {
    h.state = InteractionState::broken;
    h.failure = trial.normal.broken ? FailureMode::tensile : FailureMode::shear;
    h.max_opening = trial.normal.max_opening;
    h.rolling_angle = {};
    h.plastic_rolling_angle = {};
    const double overlap = c.initial_distance - g.distance;
    const double normal_force = overlap > 0 ? c.normal_stiffness * overlap : 0.0;
    h.shear_force = cap_shear_force(trial.shear_force, normal_force * s.tan_friction_contact);
    PairActions out = pair_actions(g, normal_force, h.shear_force, {});
    out.broke_now = true;
    return out;
  }
  h.max_opening = trial.normal.max_opening;
  h.state = trial.normal.damaged ? InteractionState::damaged : InteractionState::intact;
  h.shear_force = trial.shear_force;
  return cohesive_actions(k, g, c, s, trial, h.rolling_angle, h.plastic_rolling_angle);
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
