#include "solver/interaction_list.hpp"

#include <fmt/format.h>

namespace cdem {

void InteractionList::clear() {
  a.clear();
  b.clear();
  constant_blocks.clear();
  history_values.clear();
  history_flags.clear();
}

void InteractionList::use_layout(const InteractionLayout& l) {
  if (l == layout) return;
  if (size() > 0 || layout.flags > 0)
    throw std::logic_error(fmt::format("an interaction list of records ({}, {}, {}) cannot take ({}, {}, {})",
                                       layout.constants, layout.values, layout.flags, l.constants, l.values,
                                       l.flags));
  layout = l;
}

void InteractionList::add_pair(std::uint32_t ia, std::uint32_t ib) {
  if (layout.flags == 0) throw std::logic_error("an interaction list needs its model's layout before its first pair");
  a.push_back(ia);
  b.push_back(ib);
  const std::size_t blocks = link_blocks(a.size());  // a new block, when one begins
  constant_blocks.resize(blocks * layout.constants * kLanes, 0.0);
  history_values.resize(blocks * layout.values * kLanes, 0.0);
  history_flags.resize(blocks * layout.flags * kLanes, 0);
}

void InteractionList::reserve(std::size_t m) {
  a.reserve(m);
  b.reserve(m);
  const std::size_t blocks = link_blocks(m);
  constant_blocks.reserve(blocks * layout.constants * kLanes);
  history_values.reserve(blocks * layout.values * kLanes);
  history_flags.reserve(blocks * layout.flags * kLanes);
}

void InteractionList::append(const InteractionList& from, std::size_t k) {
  use_layout(from.layout);
  add_pair(from.a[k], from.b[k]);
  const std::size_t to = size() - 1;
  const auto copy_rows = [](const auto& src, auto& dst, std::size_t rows, std::size_t k_from, std::size_t k_to) {
    for (std::size_t r = 0; r < rows; ++r)
      dst[(k_to / kLanes * rows + r) * kLanes + k_to % kLanes] = src[(k_from / kLanes * rows + r) * kLanes + k_from % kLanes];
  };
  copy_rows(from.constant_blocks, constant_blocks, layout.constants, k, to);
  copy_rows(from.history_values, history_values, layout.values, k, to);
  copy_rows(from.history_flags, history_flags, layout.flags, k, to);
}

BlockRows InteractionList::rows(std::size_t j, ActionBlock& out) {
  return {constant_blocks.data() + j * layout.constants * kLanes, history_values.data() + j * layout.values * kLanes,
          history_flags.data() + j * layout.flags * kLanes, out.force_b, out.torque_a, out.torque_b};
}

}  // namespace cdem
