// The law phase of one model over fixed blocks of kLanes interactions (docs/performance.md). A
// model with an eight-at-once path (HasLanes) takes the full blocks through it first; every lane
// it leaves (other states, links that fail in this step, the last partial block), and every lane of
// a model without one, goes through the model's scalar evaluate. Which path an interaction takes
// depends on its own state and index only, never on the thread count.
#pragma once
#include <algorithm>
#include <cstddef>
#include <cstdint>

#include "laws/models.hpp"
#include "solver/interaction_list.hpp"
#include "solver/particles.hpp"

namespace cdem {

struct LawEvents {
  std::uint64_t tensile = 0, shear = 0;  // links broken in this evaluation
  std::uint64_t created = 0;             // contacts created
};

// Interaction k of `list` through the model's scalar law (the reference path), its actions to lane
// k % kLanes of `out`. Its events count `weight` times (0 for an interaction another rank counts,
// docs/design.md "MPI").
template <class M>
void evaluate_scalar_law(InteractionList& list, std::size_t k, const Particles& p, const typename M::Settings& s,
                         double dt, LawEvents& events, ActionBlock& out, std::uint64_t weight = 1) {
  const int lane = static_cast<int>(k % kLanes);
  const std::uint32_t ia = list.a[k], ib = list.b[k];
  const bool was_apart = list.history_flags[k / kLanes * layout_of<M>().flags * kLanes + k % kLanes] == 0;
  if (was_apart) {  // an apart candidate: skip the law unless touching
    const double reach = p.radius[ia] + p.radius[ib];
    if (norm2(p.position[ib] - p.position[ia]) > reach * reach) {
      out.set(lane, Vec3{}, Vec3{}, Vec3{});  // zeros, added all the same: the sums keep their bits
      return;
    }
  }
  typename M::History h = list.history<M>(k);
  const PairKinematics kin{p.position[ia], p.position[ib], p.radius[ia], p.radius[ib], p.velocity[ia],
                           p.velocity[ib], p.angular_velocity[ia], p.angular_velocity[ib], dt};
  const PairActions act = M::evaluate(kin, list.constants<M>(k, p.radius, s), s, h);
  list.set_history<M>(k, h);
  out.set(lane, act.force_b, act.torque_a, act.torque_b);
  if (act.broke_now) (act.failure == FailureMode::tensile ? events.tensile : events.shear) += weight;
  if (was_apart && M::is_contact(M::state(h))) events.created += weight;
}

// The pairs of block j, for a model's eight-at-once code.
inline BlockPairs block_pairs(const InteractionList& list, std::size_t j, const Particles& p, double dt) {
  return {p.position.data(), p.velocity.data(), p.angular_velocity.data(), p.radius.data(),
          &list.a[j * kLanes],  &list.b[j * kLanes], dt};
}

// Evaluates block j (of link_blocks(list.size())) of `list` at the particles' state (positions at
// t, mid-step velocities of the step dt that led there): histories updated, the actions of its
// interactions to `out` (the lanes past the list's end untouched). counted: the weight of each
// interaction's events (all 1 when null).
template <class M>
void evaluate_law_block(InteractionList& list, std::size_t j, const Particles& p, const typename M::Settings& s,
                        double dt, LawEvents& events, ActionBlock& out, const std::uint8_t* counted = nullptr) {
  const std::size_t k0 = j * kLanes;
  const int n = static_cast<int>(std::min<std::size_t>(kLanes, list.size() - k0));
  unsigned scalar = (1u << n) - 1;
  if constexpr (HasLanes<M>)
    if (n == kLanes) scalar = M::evaluate_lanes(block_pairs(list, j, p, dt), list.rows<M>(j, out), s);
  for (int i = 0; i < n; ++i)
    if (scalar >> i & 1u) evaluate_scalar_law<M>(list, k0 + i, p, s, dt, events, out, counted ? counted[k0 + i] : 1u);
}

}  // namespace cdem
