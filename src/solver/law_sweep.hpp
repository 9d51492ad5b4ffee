// How the threads of the law phase share one interaction list and add each interaction's actions
// to the particles' sums as they come, with no actions stored per interaction (docs/design.md
// "Sums"). A particle's force and torque are the sums of its interactions' actions in list order,
// added one at a time onto what the sums held: the bits of the one-thread pass, whatever the
// thread count.
//
// The list is cut into `ranges` runs of whole blocks, one thread each. A particle all of whose
// interactions lie in one range is interior to it: that range's thread adds its actions as it
// evaluates them. A boundary particle (one whose interactions lie in several ranges) has the
// actions on it kept, one slot per interaction, and once every range is done it sums its slots in
// list order. With particles numbered along space, as the assembly numbers them, few particles lie
// on a boundary: the slots take 48 bytes for each of their interactions.
#pragma once
#include <omp.h>

#include <cstddef>
#include <cstdint>
#include <deque>
#include <stdexcept>
#include <vector>

#include "solver/interaction_list.hpp"
#include "solver/law_blocks.hpp"

namespace cdem {

// Where the law phase adds the actions: one force and one torque per particle.
struct ParticleSums {
  Vec3* force;
  Vec3* torque;
};

class LawSweep {
 public:
  // The plan for `list`, whose particles are below n_particles, over `ranges` threads (at most one
  // a block). Planned again whenever the list or the thread count changes.
  void plan(const InteractionList& list, std::size_t n_particles, int ranges);
  int ranges() const { return ranges_; }
  int requested_ranges() const { return requested_; }  // the `ranges` planned for (ranges() is at most the blocks)
  std::size_t planned_size() const { return size_; }
  std::size_t held_blocks() const { return held_block_.size(); }  // blocks with a boundary particle
  std::size_t boundary_particles() const { return boundary_.size(); }
  std::size_t slots() const { return slot_force_.size(); }

  // Every block of `list` through evaluate_block(j, ActionBlock& out, LawEvents& events), which
  // updates block j's histories and writes its actions to out; the actions added to `sums`. The
  // events of all blocks summed.
  template <class EvaluateBlock>
  LawEvents run(const InteractionList& list, ParticleSums sums, EvaluateBlock&& evaluate_block);

 private:
  // The actions of block j (its lanes within the list) onto both ends' sums.
  void add_block(const InteractionList& list, std::size_t j, const ActionBlock& out, ParticleSums sums) const;
  // The same for held block h: onto the ends interior to its range, into the slots for the others.
  void add_held(const InteractionList& list, std::size_t h, const ActionBlock& out, ParticleSums sums);
  // Boundary particle q's slots, in list order.
  void add_boundary(std::size_t q, ParticleSums sums) const;

  int ranges_ = 1, requested_ = 1;
  std::size_t size_ = 0;                    // the list's size when planned
  std::vector<std::size_t> block_begin_;    // range r: blocks [block_begin_[r], block_begin_[r + 1])
  std::vector<std::uint32_t> held_block_;   // ascending
  std::vector<std::size_t> held_begin_;     // range r: held blocks [held_begin_[r], held_begin_[r + 1])
  std::vector<std::uint8_t> interior_ends_; // held lane h kLanes + i: bit 0 a, bit 1 b interior
  std::vector<std::uint32_t> first_slot_;   // held block h: its slots from here, lane by lane, a before b
  std::vector<std::uint32_t> boundary_;     // ascending
  std::vector<std::uint32_t> boundary_offset_, boundary_entry_;  // entry: a slot
  std::vector<Vec3> slot_force_, slot_torque_;  // scratch: the action on the slot's particle (-F on a)
};

// One list's plans for each thread count met since the list last changed: the thread governor
// moves between two counts and probes a third now and then, and each plan is a pass over the list.
class LawSweepPlans {
 public:
  void forget() { plans_.clear(); }  // the list changed
  LawSweep& for_ranges(const InteractionList& list, std::size_t n_particles, int ranges) {
    for (last_ = 0; last_ < plans_.size(); ++last_)
      if (plans_[last_].requested_ranges() == ranges) return plans_[last_];
    plans_.emplace_back().plan(list, n_particles, ranges);
    return plans_[last_];
  }
  const LawSweep* last() const { return last_ < plans_.size() ? &plans_[last_] : nullptr; }  // the last one used

 private:
  std::deque<LawSweep> plans_;  // a deque: a plan stays where it is as others are added
  std::size_t last_ = 0;
};

template <class EvaluateBlock>
LawEvents LawSweep::run(const InteractionList& list, ParticleSums sums, EvaluateBlock&& evaluate_block) {
  if (list.size() != size_) throw std::logic_error("the law sweep was planned for another list");
  std::uint64_t tensile = 0, shear = 0, created = 0;
  const long boundary = static_cast<long>(boundary_.size());
#pragma omp parallel num_threads(ranges_) if (ranges_ > 1) reduction(+ : tensile, shear, created)
  {
    LawEvents e;
    // Fewer threads than ranges (a team the runtime cut short) share the ranges: same bits.
    const int thread = omp_get_thread_num(), team = omp_get_num_threads();
    ActionBlock out;
    for (int r = thread; r < ranges_; r += team) {
      std::size_t h = held_begin_[r];
      for (std::size_t j = block_begin_[r]; j < block_begin_[r + 1]; ++j) {
        evaluate_block(j, out, e);
        if (h < held_begin_[r + 1] && held_block_[h] == j)
          add_held(list, h++, out, sums);
        else
          add_block(list, j, out, sums);
      }
    }
#pragma omp barrier
#pragma omp for schedule(static)
    for (long q = 0; q < boundary; ++q) add_boundary(static_cast<std::size_t>(q), sums);
    tensile += e.tensile;
    shear += e.shear;
    created += e.created;
  }
  return {tensile, shear, created};
}

}  // namespace cdem
