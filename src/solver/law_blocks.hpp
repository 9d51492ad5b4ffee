// The law phase over fixed blocks of kLanes interactions (docs/performance.md). The intact and
// damaged cohesive links of a full block that hold in this step go eight at a time through the
// law templates instantiated for core/lanes.hpp; every other interaction (other states, links
// that fail in this step, the last partial block) goes through the scalar evaluate_interaction.
// Which path a link takes depends on its own state and index only, never on the thread count.
#pragma once
#include <cstddef>
#include <cstdint>

#include "laws/interaction.hpp"
#include "solver/interaction_list.hpp"
#include "solver/particles.hpp"

namespace cdem {

struct LawEvents {
  std::uint64_t tensile = 0, shear = 0;  // links broken in this evaluation
  std::uint64_t created = 0;             // contacts created
};

// Evaluates block j (of link_blocks(list.size())) of `list` at the particles' state (positions at t, mid-step velocities of the
// step dt that led there): histories updated, actions of each interaction stored.
void evaluate_law_block(InteractionList& list, std::size_t j, const Particles& p, const LawSettings& s, double dt,
                        LawEvents& events);

// Interaction k of `list` through the scalar law (the reference path).
void evaluate_scalar_law(InteractionList& list, std::size_t k, const Particles& p, const LawSettings& s, double dt,
                         LawEvents& events);

// The eight-at-once part of a full block k0 .. k0 + kLanes - 1: evaluates the intact and damaged
// links that hold in this step, stores their histories (the normal included) and actions, and
// returns the lanes it left to the scalar law, bit i for link k0 + i.
unsigned evaluate_cohesive_lanes(InteractionList& list, std::size_t k0, const Particles& p, const LawSettings& s,
                                 double dt);

}  // namespace cdem
