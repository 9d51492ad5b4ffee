// Interactions as parallel arrays: the pair, its constants, its history and the actions of the
// last evaluation, the last three in blocks of kBlockLinks interactions for the law lanes
// (docs/performance.md). Each interaction writes only its own slots, so the laws can run in
// parallel; the particles then gather their slots in a fixed order (Adjacency), which makes the
// sums bitwise independent of the number of threads.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "laws/interaction.hpp"

namespace cdem {

// The law phase takes the interactions in fixed blocks of this many (solver/law_blocks.hpp).
inline constexpr std::size_t kBlockLinks = 8;
// The number of blocks of m interactions (the last one may be partial).
constexpr std::size_t link_blocks(std::size_t m) { return (m + kBlockLinks - 1) / kBlockLinks; }
// The members of InteractionConstants, in their order: the fields of a constant block.
inline constexpr double InteractionConstants::* kConstantFields[] = {
    &InteractionConstants::normal_stiffness, &InteractionConstants::shear_stiffness,
    &InteractionConstants::rolling_stiffness, &InteractionConstants::plastic_moment,
    &InteractionConstants::interaction_area, &InteractionConstants::initial_distance};
inline constexpr std::size_t kConstantCount = std::size(kConstantFields);
static_assert(sizeof(InteractionConstants) == kConstantCount * sizeof(double), "a member is missing above");

// One Vec3 per interaction, blocked like the constants (below): interaction k's x at
// data[slot(k)], its y kBlockLinks further, its z 2 kBlockLinks further, so that the law lanes
// store a component of a block with one vector store. The last block is padded with zeros.
struct Vec3Blocks {
  std::vector<double> data;

  static constexpr std::size_t slot(std::size_t k) { return k / kBlockLinks * 3 * kBlockLinks + k % kBlockLinks; }
  static constexpr std::size_t interaction(std::size_t slot) {  // the inverse of slot
    return slot / (3 * kBlockLinks) * kBlockLinks + slot % kBlockLinks;
  }
  static Vec3 at_slot(const double* data, std::size_t slot) {
    const double* const x = data + slot;
    return {x[0], x[kBlockLinks], x[2 * kBlockLinks]};
  }
  Vec3 operator[](std::size_t k) const { return at_slot(data.data(), slot(k)); }
  void set(std::size_t k, const Vec3& v) {
    double* const x = data.data() + slot(k);
    x[0] = v.x;
    x[kBlockLinks] = v.y;
    x[2 * kBlockLinks] = v.z;
  }
  void resize(std::size_t m) { data.resize(link_blocks(m) * 3 * kBlockLinks, 0.0); }
  std::size_t blocks() const { return data.size() / (3 * kBlockLinks); }
};

// The histories of a block of kBlockLinks interactions, member by member (lane i: interaction
// kBlockLinks j + i), so that the law lanes read and write a component of a block with one vector
// load or store. Zero bytes are kBlockLinks default histories (state none, failure none).
struct HistoryBlock {
  double shear_force[3][kBlockLinks] = {};
  double normal[3][kBlockLinks] = {};
  double rolling_angle[3][kBlockLinks] = {};
  double plastic_rolling_angle[3][kBlockLinks] = {};
  double max_opening[kBlockLinks] = {};
  InteractionState state[kBlockLinks] = {};
  FailureMode failure[kBlockLinks] = {};
};
static_assert(sizeof(HistoryBlock) == (13 * sizeof(double) + 2) * kBlockLinks,
              "no padding bytes: the tests compare blocks as their bytes");

struct InteractionList {
  std::vector<std::uint32_t> a, b;
  // The constants, which never change once an interaction is added, blocked for the law lanes:
  // field f of interaction k is constant_blocks[constant_slot(k) + f * kBlockLinks], so that a
  // field of a block is kBlockLinks consecutive doubles (one vector load, not a gather). The last
  // block is padded with zeros. One interaction's: constants(k).
  std::vector<double> constant_blocks;
  std::vector<HistoryBlock> history_blocks;  // interaction k's: history(k), set_history(k, h)
  Vec3Blocks force_b, torque_a, torque_b;  // actions of the last evaluation

  std::size_t size() const { return a.size(); }
  InteractionConstants constants(std::size_t k) const;
  InteractionHistory history(std::size_t k) const;
  void set_history(std::size_t k, const InteractionHistory& h);
  InteractionState state(std::size_t k) const { return history_blocks[k / kBlockLinks].state[k % kBlockLinks]; }
  InteractionState& state(std::size_t k) { return history_blocks[k / kBlockLinks].state[k % kBlockLinks]; }
  void clear();
  void add(std::uint32_t ia, std::uint32_t ib, const InteractionConstants& c, const InteractionHistory& h);
};

// The length of InteractionList::constant_blocks for m interactions.
constexpr std::size_t constant_block_doubles(std::size_t m) {
  return link_blocks(m) * kConstantCount * kBlockLinks;
}
// Where field 0 of interaction k's constants lies in constant_blocks (field f: kBlockLinks f on).
constexpr std::size_t constant_slot(std::size_t k) {
  return k / kBlockLinks * kConstantCount * kBlockLinks + k % kBlockLinks;
}

// One interaction's records, defined here so that the scalar law's loop inlines them.
inline InteractionConstants InteractionList::constants(std::size_t k) const {
  const std::size_t slot = constant_slot(k);
  InteractionConstants c;
  for (std::size_t f = 0; f < kConstantCount; ++f) c.*kConstantFields[f] = constant_blocks[slot + f * kBlockLinks];
  return c;
}

inline InteractionHistory InteractionList::history(std::size_t k) const {
  const HistoryBlock& b = history_blocks[k / kBlockLinks];
  const std::size_t i = k % kBlockLinks;
  InteractionHistory h;
  for (int c = 0; c < 3; ++c) {
    h.shear_force[c] = b.shear_force[c][i];
    h.normal[c] = b.normal[c][i];
    h.rolling_angle[c] = b.rolling_angle[c][i];
    h.plastic_rolling_angle[c] = b.plastic_rolling_angle[c][i];
  }
  h.max_opening = b.max_opening[i];
  h.state = b.state[i];
  h.failure = b.failure[i];
  return h;
}

inline void InteractionList::set_history(std::size_t k, const InteractionHistory& h) {
  HistoryBlock& b = history_blocks[k / kBlockLinks];
  const std::size_t i = k % kBlockLinks;
  for (int c = 0; c < 3; ++c) {
    b.shear_force[c][i] = h.shear_force[c];
    b.normal[c][i] = h.normal[c];
    b.rolling_angle[c][i] = h.rolling_angle[c];
    b.plastic_rolling_angle[c][i] = h.plastic_rolling_angle[c];
  }
  b.max_opening[i] = h.max_opening;
  b.state[i] = h.state;
  b.failure[i] = h.failure;
}

// For each particle, the interactions it takes part in, in increasing interaction order.
// entry = 2 Vec3Blocks::slot(k) + side, side 0: the particle is a of interaction k, 1: it is b
// (the slot, not k, so that the gathering finds the actions without the arithmetic of slot).
struct Adjacency {
  std::vector<std::uint32_t> offset;  // size n + 1
  std::vector<std::uint32_t> entry;
  void build(std::size_t n_particles, const InteractionList& list);
};

}  // namespace cdem
