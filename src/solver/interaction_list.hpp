// Interactions as parallel arrays: the pair, what it keeps of its constants (the model's Stored:
// the rest follows from the radii) and its history, the last two in blocks of kLanes interactions
// (laws/model_fields.hpp) for the law lanes (docs/performance.md). The list
// knows the sizes of a model's records (its layout), not their meaning: the typed accessors take the
// model as a template argument. The actions of an evaluation are not kept: they are added to the
// particles' sums as they come (solver/law_sweep.hpp), which keeps 80 bytes a link out of memory.
#pragma once
#include <cstddef>
#include <cstdint>
#include <stdexcept>
#include <vector>

#include "core/lane_count.hpp"
#include "core/vec3.hpp"
#include "laws/model_fields.hpp"

namespace cdem {

// The number of blocks of m interactions (the last one may be partial).
constexpr std::size_t link_blocks(std::size_t m) { return (m + kLanes - 1) / kLanes; }

// Rows a model's interaction takes: doubles of stored constants, doubles and flag bytes of history.
struct InteractionLayout {
  std::size_t constants = 0, values = 0, flags = 0;
  bool operator==(const InteractionLayout&) const = default;
};

template <class Model>
constexpr InteractionLayout layout_of() {
  constexpr FieldCount c = constant_rows<Model>(), h = history_rows<Model>();
  static_assert(h.flags >= 1, "a history's first flag is its state");
  return {c.values, h.values, h.flags};
}

// The actions of one block of kLanes interactions in one evaluation: each Vec3 as three rows of
// kLanes (x, y, z), lane i for the block's interaction i, so that the law lanes store a component
// with one vector store. Scratch of the law phase, never part of the state.
struct ActionBlock {
  double force_b[3 * kLanes];   // F on b (on a: -F), N
  double torque_a[3 * kLanes];  // N.m
  double torque_b[3 * kLanes];

  static Vec3 at(const double* rows, int lane) { return {rows[lane], rows[kLanes + lane], rows[2 * kLanes + lane]}; }
  static void set(double* rows, int lane, const Vec3& v) {
    rows[lane] = v.x;
    rows[kLanes + lane] = v.y;
    rows[2 * kLanes + lane] = v.z;
  }
  Vec3 force(int lane) const { return at(force_b, lane); }
  void set(int lane, const Vec3& f, const Vec3& ta, const Vec3& tb) {
    set(force_b, lane, f);
    set(torque_a, lane, ta);
    set(torque_b, lane, tb);
  }
};

struct InteractionList {
  InteractionLayout layout;  // set by the first add<Model>, or given
  std::vector<std::uint32_t> a, b;
  // Block j of each: its rows, field by field (the stored constants never change once added). The
  // last block is padded with zeros (zero flags: state 0).
  std::vector<double> constant_blocks;
  std::vector<double> history_values;
  std::vector<std::uint8_t> history_flags;

  InteractionList() = default;
  explicit InteractionList(const InteractionLayout& l) : layout(l) {}

  std::size_t size() const { return a.size(); }
  void clear();
  // The state of interaction k (its history's first flag; 0: the pair does not interact).
  std::uint8_t state(std::size_t k) const { return history_flags[flag_index(k)]; }
  std::uint8_t& state(std::size_t k) { return history_flags[flag_index(k)]; }
  // Block j's rows, its actions to `out`.
  BlockRows rows(std::size_t j, ActionBlock& out);
  template <class Model>
  BlockRows rows(std::size_t j, ActionBlock& out);  // the same, with Model's layout known to the compiler

  // A new interaction at the end, its constants and history zero.
  void add_pair(std::uint32_t ia, std::uint32_t ib);
  void reserve(std::size_t m);  // room for m interactions
  // Interaction k of `from` (a list of the same layout) at the end: its constants and history
  // copied.
  void append(const InteractionList& from, std::size_t k);

  template <class Model>
  typename Model::Stored stored(std::size_t k) const;
  // Interaction k's constants, from what it stores and its particles' radii.
  template <class Model>
  typename Model::Constants constants(std::size_t k, const std::vector<double>& radius,
                                      const typename Model::Settings& s) const {
    return Model::constants(stored<Model>(k), radius[a[k]], radius[b[k]], s);
  }
  template <class Model>
  typename Model::History history(std::size_t k) const;
  template <class Model>
  void set_stored(std::size_t k, const typename Model::Stored& c);
  template <class Model>
  void set_history(std::size_t k, const typename Model::History& h);
  template <class Model>
  void add(std::uint32_t ia, std::uint32_t ib, const typename Model::Stored& c, const typename Model::History& h) {
    use_layout(layout_of<Model>());
    add_pair(ia, ib);
    set_stored<Model>(size() - 1, c);
    set_history<Model>(size() - 1, h);
  }

 private:
  std::size_t flag_index(std::size_t k) const { return k / kLanes * layout.flags * kLanes + k % kLanes; }
  void use_layout(const InteractionLayout& l);  // sets it on an empty list; throws on a mismatch
};

// One interaction's records, defined here so that the scalar law's loop inlines them.
// The typed accessors take Model's layout as a constant: the list's own is Model's (add<Model> and
// the solver's checks see to it).
template <class Model>
typename Model::Stored InteractionList::stored(std::size_t k) const {
  constexpr InteractionLayout L = layout_of<Model>();
  typename Model::Stored c;
  detail::RowReader read{constant_blocks.data() + k / kLanes * L.constants * kLanes, nullptr, k % kLanes};
  Model::stored_fields(c, read);
  return c;
}

template <class Model>
void InteractionList::set_stored(std::size_t k, const typename Model::Stored& c) {
  constexpr InteractionLayout L = layout_of<Model>();
  detail::RowWriter write{constant_blocks.data() + k / kLanes * L.constants * kLanes, nullptr, k % kLanes};
  Model::stored_fields(c, write);
}

template <class Model>
typename Model::History InteractionList::history(std::size_t k) const {
  constexpr InteractionLayout L = layout_of<Model>();
  typename Model::History h;
  const std::size_t j = k / kLanes;
  detail::RowReader read{history_values.data() + j * L.values * kLanes, history_flags.data() + j * L.flags * kLanes,
                         k % kLanes};
  Model::history_fields(h, read);
  return h;
}

template <class Model>
void InteractionList::set_history(std::size_t k, const typename Model::History& h) {
  constexpr InteractionLayout L = layout_of<Model>();
  const std::size_t j = k / kLanes;
  detail::RowWriter write{history_values.data() + j * L.values * kLanes, history_flags.data() + j * L.flags * kLanes,
                          k % kLanes};
  Model::history_fields(h, write);
}

template <class Model>
BlockRows InteractionList::rows(std::size_t j, ActionBlock& out) {
  constexpr InteractionLayout L = layout_of<Model>();
  return {constant_blocks.data() + j * L.constants * kLanes, history_values.data() + j * L.values * kLanes,
          history_flags.data() + j * L.flags * kLanes, out.force_b, out.torque_a, out.torque_b};
}

}  // namespace cdem
