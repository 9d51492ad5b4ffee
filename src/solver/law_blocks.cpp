#include "solver/law_blocks.hpp"

#include <algorithm>
#include <cstddef>
#include <vector>

#include "core/lanes.hpp"
#include "laws/interaction_law.hpp"

namespace cdem {

void evaluate_scalar_law(InteractionList& list, std::size_t k, const Particles& p, const LawSettings& s, double dt,
                         LawEvents& events) {
  const std::uint32_t ia = list.a[k], ib = list.b[k];
  InteractionHistory& h = list.history[k];
  if (h.state == InteractionState::none) {  // an apart candidate: skip the law unless touching
    const double reach = p.radius[ia] + p.radius[ib];
    if (norm2(p.position[ib] - p.position[ia]) > reach * reach) {
      for (Vec3Blocks* v : {&list.force_b, &list.torque_a, &list.torque_b}) v->set(k, Vec3{});
      return;
    }
  }
  const PairKinematics kin{p.position[ia], p.position[ib], p.radius[ia], p.radius[ib], p.velocity[ia],
                           p.velocity[ib], p.angular_velocity[ia], p.angular_velocity[ib], dt};
  const bool was_apart = h.state == InteractionState::none;
  const PairActions act = evaluate_interaction(kin, list.constants(k), s, h);
  list.force_b.set(k, act.force_b);
  list.torque_a.set(k, act.torque_a);
  list.torque_b.set(k, act.torque_b);
  if (act.broke_now) (h.failure == FailureMode::tensile ? events.tensile : events.shear) += 1;
  if (was_apart && h.state == InteractionState::contact) ++events.created;
}

std::size_t law_blocks(std::size_t m) { return (m + kLanes - 1) / kLanes; }

void evaluate_law_block(InteractionList& list, std::size_t j, const Particles& p, const LawSettings& s, double dt,
                        LawEvents& events) {
  const std::size_t k0 = j * kLanes;
  const int n = static_cast<int>(std::min<std::size_t>(kLanes, list.size() - k0));
  const unsigned scalar = n == kLanes ? evaluate_cohesive_lanes(list, k0, p, s, dt) : (1u << n) - 1;
  for (int i = 0; i < n; ++i)
    if (scalar >> i & 1u) evaluate_scalar_law(list, k0 + i, p, s, dt, events);
}

namespace {

// What the lanes read of a record, as consecutive doubles at fixed places.
// History: shear_force, normal, rolling_angle, plastic_rolling_angle, max_opening.
constexpr std::size_t kHistoryDoubles = 13;
constexpr std::size_t kHistoryStride = sizeof(InteractionHistory) / sizeof(double);
static_assert(sizeof(InteractionHistory) % sizeof(double) == 0);
static_assert(offsetof(InteractionHistory, shear_force) == 0 &&
              offsetof(InteractionHistory, normal) == 3 * sizeof(double) &&
              offsetof(InteractionHistory, rolling_angle) == 6 * sizeof(double) &&
              offsetof(InteractionHistory, plastic_rolling_angle) == 9 * sizeof(double) &&
              offsetof(InteractionHistory, max_opening) == 12 * sizeof(double));
static_assert(kBlockLinks == kLanes, "a block of the list is one pack of lanes");
static_assert(sizeof(Vec3) == 3 * sizeof(double));

Vec3Lanes load_vec3(const std::vector<Vec3>& v, const std::uint32_t* index) {  // lane i: v[index[i]]
  return vec3_of(load_columns<3, 3>(&v[0].x, index));
}

// Lanes `keep` of x into the block of a Vec3Blocks that begins at interaction k0: three masked
// vector stores, one a component.
void store_vec3(Vec3Blocks& v, std::size_t k0, const Vec3Lanes& x, const LaneMask& keep) {
  double* const d = v.data.data() + Vec3Blocks::slot(k0);
  stdx::where(keep, x.x).copy_to(d, stdx::element_aligned);
  stdx::where(keep, x.y).copy_to(d + kLanes, stdx::element_aligned);
  stdx::where(keep, x.z).copy_to(d + 2 * kLanes, stdx::element_aligned);
}

}  // namespace

// flatten: the law templates inline into one body, so that the packs stay in registers (GCC
// otherwise keeps the larger ones out of line and passes the packs through memory).
[[gnu::flatten]] unsigned evaluate_cohesive_lanes(InteractionList& list, std::size_t k0, const Particles& p,
                                                  const LawSettings& s, double dt) {
  constexpr unsigned all = (1u << kLanes) - 1;
  InteractionHistory* const h = &list.history[k0];
  unsigned scalar = 0;
  for (int i = 0; i < kLanes; ++i)
    if (h[i].state != InteractionState::intact && h[i].state != InteractionState::damaged) scalar |= 1u << i;
  if (scalar == all) return all;

  const std::uint32_t* const a = &list.a[k0];
  const std::uint32_t* const b = &list.b[k0];
  const PairKinematicsOf<Lanes> kin{load_vec3(p.position, a),
                                    load_vec3(p.position, b),
                                    load_columns<1, 1>(p.radius.data(), a)[0],
                                    load_columns<1, 1>(p.radius.data(), b)[0],
                                    load_vec3(p.velocity, a),
                                    load_vec3(p.velocity, b),
                                    load_vec3(p.angular_velocity, a),
                                    load_vec3(p.angular_velocity, b),
                                    dt};
  // Field f of the block's constants: kLanes consecutive doubles (InteractionList::constant_blocks).
  const double* const cb = &list.constant_blocks[k0 * kConstantCount];
  const auto field = [cb](std::size_t f) { return Lanes(cb + f * kLanes, stdx::element_aligned); };
  const InteractionConstantsOf<Lanes> con{field(0), field(1), field(2), field(3), field(4), field(5)};
  static_assert(kConstantCount == 6);
  const Columns<kHistoryDoubles> hc = load_columns<kHistoryDoubles, kHistoryStride>(&h[0].shear_force.x, kConsecutive);
  Vec3Lanes rolling_angle{hc[6], hc[7], hc[8]};
  Vec3Lanes plastic_rolling_angle{hc[9], hc[10], hc[11]};

  // The same templates, in the same order, as cohesive_law does for one link.
  const PairGeometryOf<Lanes> g = pair_geometry(kin, Vec3Lanes{hc[3], hc[4], hc[5]});
  const CohesiveTrialOf<Lanes> trial = cohesive_trial(kin, g, con, s, hc[12], Vec3Lanes{hc[0], hc[1], hc[2]});
  const PairActionsOf<Lanes> out = cohesive_actions(kin, g, con, s, trial, rolling_angle, plastic_rolling_angle);

  // A link that fails in this step is left to the scalar law, from its untouched history.
  const LaneMask fails = trial.normal.broken || trial.shear_failure;
  for (int i = 0; i < kLanes; ++i)
    if (fails[i]) scalar |= 1u << i;
  const LaneMask keep = lanes_of([scalar](int i) { return scalar >> i & 1u; }) == 0;
  store_vec3(list.force_b, k0, out.force_b, keep);
  store_vec3(list.torque_a, k0, out.torque_a, keep);
  store_vec3(list.torque_b, k0, out.torque_b, keep);
  for (int i = 0; i < kLanes; ++i) {
    if (scalar >> i & 1u) continue;
    InteractionHistory& hi = h[i];
    hi.shear_force = lane(trial.shear_force, i);
    hi.normal = lane(g.normal, i);
    hi.rolling_angle = lane(rolling_angle, i);
    hi.plastic_rolling_angle = lane(plastic_rolling_angle, i);
    hi.max_opening = trial.normal.max_opening[i];
    hi.state = trial.normal.damaged[i] ? InteractionState::damaged : InteractionState::intact;
  }
  return scalar;
}

}  // namespace cdem
