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
  InteractionHistory h = list.history(k);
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
  list.set_history(k, h);
  list.force_b.set(k, act.force_b);
  list.torque_a.set(k, act.torque_a);
  list.torque_b.set(k, act.torque_b);
  if (act.broke_now) (h.failure == FailureMode::tensile ? events.tensile : events.shear) += 1;
  if (was_apart && h.state == InteractionState::contact) ++events.created;
}

void evaluate_law_block(InteractionList& list, std::size_t j, const Particles& p, const LawSettings& s, double dt,
                        LawEvents& events) {
  const std::size_t k0 = j * kLanes;
  const int n = static_cast<int>(std::min<std::size_t>(kLanes, list.size() - k0));
  const unsigned scalar = n == kLanes ? evaluate_cohesive_lanes(list, k0, p, s, dt) : (1u << n) - 1;
  for (int i = 0; i < n; ++i)
    if (scalar >> i & 1u) evaluate_scalar_law(list, k0 + i, p, s, dt, events);
}

namespace {

static_assert(kBlockLinks == kLanes, "a block of the list is one pack of lanes");
static_assert(sizeof(Vec3) == 3 * sizeof(double));

Vec3Lanes load_vec3(const std::vector<Vec3>& v, const std::uint32_t* index) {  // lane i: v[index[i]]
  return vec3_of(load_columns<3, 3>(&v[0].x, index));
}

// A block's rows (HistoryBlock, Vec3Blocks): kLanes consecutive doubles a component.
Lanes load_row(const double* row) { return Lanes(row, stdx::element_aligned); }
Vec3Lanes load_rows(const double (&rows)[3][kLanes]) {
  return {load_row(rows[0]), load_row(rows[1]), load_row(rows[2])};
}
// Lanes `keep` of x into the rows at d: three masked vector stores.
void store_rows(double* d, const Vec3Lanes& x, const LaneMask& keep) {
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
  HistoryBlock& h = list.history_blocks[k0 / kLanes];
  unsigned scalar = 0;
  for (int i = 0; i < kLanes; ++i)
    if (h.state[i] != InteractionState::intact && h.state[i] != InteractionState::damaged) scalar |= 1u << i;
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
  Vec3Lanes rolling_angle = load_rows(h.rolling_angle);
  Vec3Lanes plastic_rolling_angle = load_rows(h.plastic_rolling_angle);

  // The same templates, in the same order, as cohesive_law does for one link.
  const PairGeometryOf<Lanes> g = pair_geometry(kin, load_rows(h.normal));
  const CohesiveTrialOf<Lanes> trial =
      cohesive_trial(kin, g, con, s, load_row(h.max_opening), load_rows(h.shear_force));
  const PairActionsOf<Lanes> out = cohesive_actions(kin, g, con, s, trial, rolling_angle, plastic_rolling_angle);

  // A link that fails in this step is left to the scalar law, from its untouched history.
  const LaneMask fails = trial.normal.broken || trial.shear_failure;
  for (int i = 0; i < kLanes; ++i)
    if (fails[i]) scalar |= 1u << i;
  const LaneMask keep = lanes_of([scalar](int i) { return scalar >> i & 1u; }) == 0;
  store_rows(h.shear_force[0], trial.shear_force, keep);
  store_rows(h.normal[0], g.normal, keep);
  store_rows(h.rolling_angle[0], rolling_angle, keep);
  store_rows(h.plastic_rolling_angle[0], plastic_rolling_angle, keep);
  stdx::where(keep, trial.normal.max_opening).copy_to(h.max_opening, stdx::element_aligned);
  for (int i = 0; i < kLanes; ++i)
    if (keep[i]) h.state[i] = trial.normal.damaged[i] ? InteractionState::damaged : InteractionState::intact;
  store_rows(&list.force_b.data[Vec3Blocks::slot(k0)], out.force_b, keep);
  store_rows(&list.torque_a.data[Vec3Blocks::slot(k0)], out.torque_a, keep);
  store_rows(&list.torque_b.data[Vec3Blocks::slot(k0)], out.torque_b, keep);
  return scalar;
}

}  // namespace cdem
