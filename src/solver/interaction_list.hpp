// Interactions as parallel arrays: the pair, its constants, its history and the actions of the
// last evaluation. Each interaction writes only its own slots, so the laws can run in parallel;
// the particles then gather their slots in a fixed order (Adjacency), which makes the sums
// bitwise independent of the number of threads.
#pragma once
#include <cstddef>
#include <cstdint>
#include <vector>

#include "laws/interaction.hpp"

namespace cdem {

// The law phase takes the interactions in fixed blocks of this many (solver/law_blocks.hpp).
inline constexpr std::size_t kBlockLinks = 8;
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
  static Vec3 at(const double* data, std::size_t k) {
    const double* const x = data + slot(k);
    return {x[0], x[kBlockLinks], x[2 * kBlockLinks]};
  }
  Vec3 operator[](std::size_t k) const { return at(data.data(), k); }
  void set(std::size_t k, const Vec3& v) {
    double* const x = data.data() + slot(k);
    x[0] = v.x;
    x[kBlockLinks] = v.y;
    x[2 * kBlockLinks] = v.z;
  }
  void resize(std::size_t m) { data.resize((m + kBlockLinks - 1) / kBlockLinks * 3 * kBlockLinks, 0.0); }
  std::size_t blocks() const { return data.size() / (3 * kBlockLinks); }
};

struct InteractionList {
  std::vector<std::uint32_t> a, b;
  // The constants, which never change once an interaction is added, blocked for the law lanes:
  // field f of interaction k is constant_blocks[(k / kBlockLinks * kConstantCount + f) *
  // kBlockLinks + k % kBlockLinks], so that a field of a block is kBlockLinks consecutive doubles
  // (one vector load, not a gather). The last block is padded with zeros. One interaction's:
  // constants(k).
  std::vector<double> constant_blocks;
  std::vector<InteractionHistory> history;
  Vec3Blocks force_b, torque_a, torque_b;  // actions of the last evaluation

  std::size_t size() const { return a.size(); }
  InteractionConstants constants(std::size_t k) const;
  void clear();
  void add(std::uint32_t ia, std::uint32_t ib, const InteractionConstants& c, const InteractionHistory& h);
};

// The length of InteractionList::constant_blocks for m interactions.
constexpr std::size_t constant_block_doubles(std::size_t m) {
  return (m + kBlockLinks - 1) / kBlockLinks * kConstantCount * kBlockLinks;
}

// For each particle, the interactions it takes part in, in increasing interaction order.
// entry = 2 k + side, side 0: the particle is a of interaction k, 1: it is b.
struct Adjacency {
  std::vector<std::uint32_t> offset;  // size n + 1
  std::vector<std::uint32_t> entry;
  void build(std::size_t n_particles, const InteractionList& list);
};

}  // namespace cdem
