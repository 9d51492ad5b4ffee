#include "solver/interaction_list.hpp"

namespace cdem {

void InteractionList::clear() {
  a.clear();
  b.clear();
  constant_blocks.clear();
  history_blocks.clear();
  force_b.data.clear();
  torque_a.data.clear();
  torque_b.data.clear();
}

void InteractionList::add(std::uint32_t ia, std::uint32_t ib, const InteractionConstants& c,
                          const InteractionHistory& h) {
  a.push_back(ia);
  b.push_back(ib);
  constant_blocks.resize(constant_block_doubles(a.size()), 0.0);  // a new block, when one begins
  const std::size_t slot = constant_slot(a.size() - 1);
  for (std::size_t f = 0; f < kConstantCount; ++f) constant_blocks[slot + f * kBlockLinks] = c.*kConstantFields[f];
  history_blocks.resize(link_blocks(a.size()));
  set_history(a.size() - 1, h);
  for (Vec3Blocks* v : {&force_b, &torque_a, &torque_b}) v->resize(a.size());
}

void Adjacency::build(std::size_t n_particles, const InteractionList& list) {
  offset.assign(n_particles + 1, 0);
  for (std::size_t k = 0; k < list.size(); ++k) {
    ++offset[list.a[k] + 1];
    ++offset[list.b[k] + 1];
  }
  for (std::size_t i = 0; i < n_particles; ++i) offset[i + 1] += offset[i];
  entry.assign(offset.back(), 0);
  std::vector<std::uint32_t> fill(offset.begin(), offset.end() - 1);
  for (std::size_t k = 0; k < list.size(); ++k) {  // increasing k: a fixed gathering order
    entry[fill[list.a[k]]++] = static_cast<std::uint32_t>(2 * Vec3Blocks::slot(k));
    entry[fill[list.b[k]]++] = static_cast<std::uint32_t>(2 * Vec3Blocks::slot(k) + 1);
  }
}

}  // namespace cdem
