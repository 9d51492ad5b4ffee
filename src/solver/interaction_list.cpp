#include "solver/interaction_list.hpp"

namespace cdem {
namespace {

// Where field 0 of interaction k's constants lies in constant_blocks (field f: kBlockLinks * f on).
std::size_t constant_slot(std::size_t k) {
  return k / kBlockLinks * kConstantCount * kBlockLinks + k % kBlockLinks;
}

}  // namespace

InteractionConstants InteractionList::constants(std::size_t k) const {
  const std::size_t slot = constant_slot(k);
  InteractionConstants c;
  for (std::size_t f = 0; f < kConstantCount; ++f) c.*kConstantFields[f] = constant_blocks[slot + f * kBlockLinks];
  return c;
}

InteractionHistory InteractionList::history(std::size_t k) const {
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

void InteractionList::set_history(std::size_t k, const InteractionHistory& h) {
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
