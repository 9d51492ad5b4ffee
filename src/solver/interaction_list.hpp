// Interactions as parallel arrays: the pair, its constants, its history and the actions of the
// last evaluation. Each interaction writes only its own slots, so the laws can run in parallel;
// the particles then gather their slots in a fixed order (Adjacency), which makes the sums
// bitwise independent of the number of threads.
#pragma once
#include <cstdint>
#include <vector>

#include "laws/interaction.hpp"

namespace cdem {

struct InteractionList {
  std::vector<std::uint32_t> a, b;
  std::vector<InteractionConstants> constants;
  std::vector<InteractionHistory> history;
  std::vector<Vec3> force_b, torque_a, torque_b;  // actions of the last evaluation

  std::size_t size() const { return a.size(); }
  void clear();
  void add(std::uint32_t ia, std::uint32_t ib, const InteractionConstants& c, const InteractionHistory& h);
};

// For each particle, the interactions it takes part in, in increasing interaction order.
// entry = 2 k + side, side 0: the particle is a of interaction k, 1: it is b.
struct Adjacency {
  std::vector<std::uint32_t> offset;  // size n + 1
  std::vector<std::uint32_t> entry;
  void build(std::size_t n_particles, const InteractionList& list);
};

}  // namespace cdem
