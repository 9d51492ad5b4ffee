// One evaluation of an interaction of the paper's model (cohesive link, broken link or contact) over
// one time step: the pure function that both the solver and `cdem law` call, docs/model.md 1.1-1.7.
// The pieces of a cohesive link that holds are templates on the number type, which the model also
// instantiates for eight links at once (laws/cohesive_mtl_lanes.cpp); the rest is for one interaction.
#pragma once
#include "laws/cohesive_normal.hpp"
#include "laws/interaction.hpp"
#include "laws/pair_geometry.hpp"
#include "laws/rolling.hpp"
#include "laws/shear.hpp"
#include "laws/softening.hpp"

namespace cdem {

// Advances theta_e = theta_r - theta_p (elastic_rolling_angle) by one step and returns the MTL
// moment Mr (Eqs. 5-9). theta_r and theta_p each follow dtheta_r and the frame linearly, so their
// difference takes the same carry and increment (docs/model.md 1.7).
template <class T>
inline Vec3Of<T> advance_rolling(const PairKinematicsOf<T>& k, const PairGeometryOf<T>& g,
                                 const InteractionConstantsOf<T>& c, const LawSettings& s,
                                 Vec3Of<T>& elastic_rolling_angle) {
  Vec3Of<T> elastic = elastic_rolling_angle;
  if (s.carry_rolling_frame) elastic = carry_with_spin(elastic, g.spin);
  elastic += rolling_increment(g.normal_old, g.normal, g.branch_a, g.branch_b, k.angular_velocity_a,
                               k.angular_velocity_b, k.dt);
  const RollingResultOf<T> r = rolling_moment(elastic, g.normal, c.rolling_stiffness, c.plastic_moment);
  elastic_rolling_angle = r.elastic_rolling_angle;
  return r.moment;
}
inline Vec3 advance_rolling(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                            const LawSettings& s, InteractionHistory& h) {
  return advance_rolling(k, g, c, s, h.elastic_rolling_angle);
}

inline void reset_friction_history(InteractionHistory& h) {
  h.shear_force = {};
  h.elastic_rolling_angle = {};
}

// Compression and Coulomb friction about a reference distance, the law of a broken link
// (reference D_init, docs/model.md 1.5) and of a contact (reference Ra + Rb, docs/model.md 1.6).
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

// The trial state of an intact or damaged cohesive link (docs/model.md 1.4-1.5): its normal law, the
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
                                                                 c.normal_stiffness, tensile_force,
                                                                 link_softening(c.initial_distance, s));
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
                                         const CohesiveTrialOf<T>& trial, Vec3Of<T>& elastic_rolling_angle) {
  const Vec3Of<T> moment = s.mtl_enabled ? advance_rolling(k, g, c, s, elastic_rolling_angle) : Vec3Of<T>{};
  return pair_actions(g, trial.normal.normal_force, trial.shear_force, moment);
}

// Intact or damaged cohesive link: normal law of 1.4, Mohr-Coulomb f1 of 1.5, MTL of 1.7.
// A tensile (delta >= delta_max) or shear (f1 > 0) failure turns it into a broken link in the
// same step, whose actions are those of the broken state with a reset MTL (docs/model.md 1.5).
inline PairActions cohesive_law(const PairKinematics& k, const PairGeometry& g, const InteractionConstants& c,
                                const LawSettings& s, InteractionHistory& h) {
  const CohesiveTrial trial = cohesive_trial(k, g, c, s, h.max_opening, h.shear_force);
  if (trial.normal.broken || trial.shear_failure) {
    h.state = InteractionState::broken;
    h.failure = trial.normal.broken ? FailureMode::tensile : FailureMode::shear;
    h.max_opening = trial.normal.max_opening;
    h.elastic_rolling_angle = {};
    const double overlap = c.initial_distance - g.distance;
    const double normal_force = overlap > 0 ? c.normal_stiffness * overlap : 0.0;
    h.shear_force = cap_shear_force(trial.shear_force, normal_force * s.tan_friction_contact);
    PairActions out = pair_actions(g, normal_force, h.shear_force, {});
    out.broke_now = true;
    out.failure = h.failure;
    return out;
  }
  h.max_opening = trial.normal.max_opening;
  h.state = trial.normal.damaged ? InteractionState::damaged : InteractionState::intact;
  h.shear_force = trial.shear_force;
  return cohesive_actions(k, g, c, s, trial, h.elastic_rolling_angle);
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
    return pair_actions(g, c.normal_stiffness * (c.initial_distance - g.distance), {}, {});
  }
  return frictional_law(k, g, c, s, h);
}

// Evaluates the interaction in its current state and updates its history.
inline PairActions evaluate_interaction(const PairKinematics& k, const InteractionConstants& c,
                                        const LawSettings& s, InteractionHistory& h) {
  const PairGeometry g = pair_geometry(k);
  PairActions out;
  switch (h.state) {
    case InteractionState::intact:
    case InteractionState::damaged: out = cohesive_law(k, g, c, s, h); break;
    case InteractionState::broken: out = frictional_law(k, g, c, s, h); break;
    case InteractionState::contact:
    case InteractionState::none: out = contact_law(k, g, c, s, h); break;
  }
  return out;
}

}  // namespace cdem
