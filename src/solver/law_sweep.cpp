#include "solver/law_sweep.hpp"

#include <algorithm>

namespace cdem {

void LawSweep::plan(const InteractionList& list, std::size_t n_particles, int ranges) {
  size_ = list.size();
  requested_ = ranges;
  const std::size_t blocks = link_blocks(size_);
  ranges_ = static_cast<int>(std::clamp<std::size_t>(static_cast<std::size_t>(std::max(ranges, 1)), 1,
                                                     std::max<std::size_t>(blocks, 1)));
  ranges_ = std::min(ranges_, 0xFFFE);  // a range number fits the marks below
  block_begin_.resize(static_cast<std::size_t>(ranges_) + 1);
  for (int r = 0; r <= ranges_; ++r) block_begin_[r] = blocks * static_cast<std::size_t>(r) / static_cast<std::size_t>(ranges_);
  held_block_.clear();
  interior_ends_.clear();
  first_slot_.clear();
  boundary_.clear();
  boundary_offset_.assign(1, 0);
  boundary_entry_.clear();
  held_begin_.assign(static_cast<std::size_t>(ranges_) + 1, 0);
  if (ranges_ > 1) {
    // The first and last range each particle has an interaction in (ranges ascend with k).
    constexpr std::uint16_t none = 0xFFFF;
    std::vector<std::uint16_t> first(n_particles, none), last(n_particles, none);
    for (int r = 0; r < ranges_; ++r)
      for (std::size_t k = block_begin_[r] * kLanes; k < std::min(size_, block_begin_[r + 1] * kLanes); ++k)
        for (std::uint32_t i : {list.a[k], list.b[k]}) {
          if (first[i] == none) first[i] = static_cast<std::uint16_t>(r);
          last[i] = static_cast<std::uint16_t>(r);
        }
    const auto interior = [&](std::uint32_t i) { return first[i] == last[i]; };
    for (int r = 0; r < ranges_; ++r) {
      held_begin_[r] = held_block_.size();
      for (std::size_t j = block_begin_[r]; j < block_begin_[r + 1]; ++j) {
        std::uint8_t ends[kLanes] = {};
        bool held = false;
        for (std::size_t k = j * kLanes, i = 0; k < std::min(size_, (j + 1) * kLanes); ++k, ++i) {
          ends[i] = static_cast<std::uint8_t>((interior(list.a[k]) ? 1u : 0u) | (interior(list.b[k]) ? 2u : 0u));
          held = held || ends[i] != 3;
        }
        if (!held) continue;
        held_block_.push_back(static_cast<std::uint32_t>(j));
        interior_ends_.insert(interior_ends_.end(), ends, ends + kLanes);
      }
    }
    held_begin_[static_cast<std::size_t>(ranges_)] = held_block_.size();
    // A slot for each boundary end, in list order (held blocks ascend); each boundary particle's
    // slots by counting sort.
    std::vector<std::uint32_t> index(n_particles, 0);
    for (std::uint32_t i = 0; i < n_particles; ++i)
      if (first[i] != none && !interior(i)) {
        index[i] = static_cast<std::uint32_t>(boundary_.size());
        boundary_.push_back(i);
      }
    boundary_offset_.assign(boundary_.size() + 1, 0);
    first_slot_.resize(held_block_.size());
    const auto for_each_entry = [&](auto&& take) {
      std::uint32_t slot = 0;
      for (std::size_t h = 0; h < held_block_.size(); ++h) {
        first_slot_[h] = slot;
        for (std::size_t i = 0; i < kLanes; ++i) {
          const std::size_t k = held_block_[h] * kLanes + i;
          if (k >= size_) break;
          const std::uint8_t ends = interior_ends_[h * kLanes + i];
          if (!(ends & 1u)) take(index[list.a[k]], slot++);
          if (!(ends & 2u)) take(index[list.b[k]], slot++);
        }
      }
    };
    for_each_entry([&](std::uint32_t q, std::uint32_t) { ++boundary_offset_[q + 1]; });
    for (std::size_t q = 0; q < boundary_.size(); ++q) boundary_offset_[q + 1] += boundary_offset_[q];
    boundary_entry_.resize(boundary_offset_.back());
    std::vector<std::uint32_t> fill(boundary_offset_.begin(), boundary_offset_.end() - 1);
    for_each_entry([&](std::uint32_t q, std::uint32_t entry) { boundary_entry_[fill[q]++] = entry; });
  }
  slot_force_.resize(boundary_entry_.size());
  slot_force_.shrink_to_fit();
  slot_torque_.assign(slot_force_.size(), Vec3{});
  slot_torque_.shrink_to_fit();
}

// a - x is a + (-x), bit for bit: the sums are those of a pass that adds -F to a and F to b.
// Consecutive lanes mostly share their a (the list is in (a, b) order): its sums stay in registers
// over the run, the same additions without a store and a reload between each.
void LawSweep::add_block(const InteractionList& list, std::size_t j, const ActionBlock& out, ParticleSums sums) const {
  const std::size_t k0 = j * kLanes;
  const int n = static_cast<int>(std::min<std::size_t>(kLanes, list.size() - k0));
  std::uint32_t run = list.a[k0];
  Vec3 f_run = sums.force[run], t_run = sums.torque[run];
  for (int i = 0; i < n; ++i) {
    const std::uint32_t a = list.a[k0 + i], b = list.b[k0 + i];  // b is never the run's a: a != b
    if (a != run) {
      sums.force[run] = f_run;
      sums.torque[run] = t_run;
      run = a;
      f_run = sums.force[run];
      t_run = sums.torque[run];
    }
    const Vec3 f = out.force(i);
    f_run -= f;
    t_run += ActionBlock::at(out.torque_a, i);
    sums.force[b] += f;
    sums.torque[b] += ActionBlock::at(out.torque_b, i);
  }
  sums.force[run] = f_run;
  sums.torque[run] = t_run;
}

void LawSweep::add_held(const InteractionList& list, std::size_t h, const ActionBlock& out, ParticleSums sums) {
  const std::size_t k0 = std::size_t{held_block_[h]} * kLanes;
  const int n = static_cast<int>(std::min<std::size_t>(kLanes, list.size() - k0));
  std::uint32_t slot = first_slot_[h];
  for (int i = 0; i < n; ++i) {
    const std::uint8_t ends = interior_ends_[h * kLanes + static_cast<std::size_t>(i)];
    const std::uint32_t a = list.a[k0 + i], b = list.b[k0 + i];
    const Vec3 f = out.force(i);
    if (ends & 1u) {
      sums.force[a] -= f;
      sums.torque[a] += ActionBlock::at(out.torque_a, i);
    } else {
      slot_force_[slot] = -f;  // added later: x + (-f) is x - f, bit for bit
      slot_torque_[slot++] = ActionBlock::at(out.torque_a, i);
    }
    if (ends & 2u) {
      sums.force[b] += f;
      sums.torque[b] += ActionBlock::at(out.torque_b, i);
    } else {
      slot_force_[slot] = f;
      slot_torque_[slot++] = ActionBlock::at(out.torque_b, i);
    }
  }
}

void LawSweep::add_boundary(std::size_t q, ParticleSums sums) const {
  const std::uint32_t i = boundary_[q];
  Vec3 f = sums.force[i], t = sums.torque[i];
  for (std::uint32_t e = boundary_offset_[q]; e < boundary_offset_[q + 1]; ++e) {
    f += slot_force_[boundary_entry_[e]];
    t += slot_torque_[boundary_entry_[e]];
  }
  sums.force[i] = f;
  sums.torque[i] = t;
}

}  // namespace cdem
