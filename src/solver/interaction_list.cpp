#include "solver/interaction_list.hpp"

namespace cdem {

void InteractionList::clear() {
  a.clear();
  b.clear();
  constants.clear();
  history.clear();
  force_b.clear();
  torque_a.clear();
  torque_b.clear();
}

void InteractionList::add(std::uint32_t ia, std::uint32_t ib, const InteractionConstants& c,
                          const InteractionHistory& h) {
  a.push_back(ia);
  b.push_back(ib);
  constants.push_back(c);
  history.push_back(h);
  force_b.push_back({});
  torque_a.push_back({});
  torque_b.push_back({});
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
    entry[fill[list.a[k]]++] = static_cast<std::uint32_t>(2 * k);
    entry[fill[list.b[k]]++] = static_cast<std::uint32_t>(2 * k + 1);
  }
}

}  // namespace cdem
