// The eight-at-once path of the paper's model (docs/performance.md): the intact and damaged links
// of a full block that hold in this step go through the law templates instantiated for
// core/lanes.hpp; the other lanes are left to the scalar law. Which path a link takes depends on
// its own state only, never on the thread count.
#include "laws/cohesive_mtl_model.hpp"

namespace cdem {

// flatten: the law templates inline into one body, so that the packs stay in registers (GCC
// otherwise keeps the larger ones out of line and passes the packs through memory).
[[gnu::flatten]] unsigned CohesiveMtlModel::evaluate_lanes(const BlockPairs& pairs, const BlockRows& rows,
                                                           const Settings& s) {
  constexpr unsigned all = (1u << kLanes) - 1;
  std::uint8_t* const state = rows.flags;
  unsigned scalar = 0;
  for (int i = 0; i < kLanes; ++i)
    if (state[i] != static_cast<std::uint8_t>(InteractionState::intact) &&
        state[i] != static_cast<std::uint8_t>(InteractionState::damaged))
      scalar |= 1u << i;
  if (scalar == all) return all;

  const PairKinematicsOf<Lanes> kin = load_kinematics(pairs);
  // The constants from the radii and D_init (row 0), as the scalar law computes them.
  const InteractionConstantsOf<Lanes> con =
      interaction_constants<Lanes>(kin.radius_a, kin.radius_b, load_row(rows.constants), s.stiffness);
  double* const v = rows.values;
  Vec3Lanes elastic_rolling_angle = load_rows(v + elastic_rolling_angle_row * kLanes);

  // The same templates, in the same order, as cohesive_law does for one link.
  const PairGeometryOf<Lanes> g = pair_geometry(kin);
  const CohesiveTrialOf<Lanes> trial = cohesive_trial(kin, g, con, s, load_row(v + max_opening_row * kLanes),
                                                      load_rows(v + shear_force_row * kLanes));
  const PairActionsOf<Lanes> out = cohesive_actions(kin, g, con, s, trial, elastic_rolling_angle);

  // A link that fails in this step is left to the scalar law, from its untouched history.
  const LaneMask fails = trial.normal.broken || trial.shear_failure;
  for (int i = 0; i < kLanes; ++i)
    if (fails[i]) scalar |= 1u << i;
  const LaneMask keep = lanes_of([scalar](int i) { return scalar >> i & 1u; }) == 0;
  store_rows(v + shear_force_row * kLanes, trial.shear_force, keep);
  store_rows(v + elastic_rolling_angle_row * kLanes, elastic_rolling_angle, keep);
  store_row(v + max_opening_row * kLanes, trial.normal.max_opening, keep);
  for (int i = 0; i < kLanes; ++i)
    if (keep[i])
      state[i] = static_cast<std::uint8_t>(trial.normal.damaged[i] ? InteractionState::damaged : InteractionState::intact);
  store_rows(rows.force_b, out.force_b, keep);
  store_rows(rows.torque_a, out.torque_a, keep);
  store_rows(rows.torque_b, out.torque_b, keep);
  return scalar;
}

}  // namespace cdem
