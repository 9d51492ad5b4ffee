// Interactions as parallel arrays: the pair, its constants, its history and the actions of the
// last evaluation, the last three in blocks of kLanes interactions (laws/model_fields.hpp) for the
// law lanes (docs/performance.md). The list knows the sizes of a model's records (its layout), not
// their meaning: the typed accessors take the model as a template argument. Each interaction
// writes only its own slots, so the laws can run in parallel; the particles then gather their
// slots in a fixed order (Adjacency), which makes the sums bitwise independent of the thread count.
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

// Rows a model's interaction takes: doubles of constants, doubles and flag bytes of history.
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

// One Vec3 per interaction, blocked: interaction k's x at data[slot(k)], its y kLanes further,
// its z 2 kLanes further, so that the law lanes store a component of a block with one vector
// store. The last block is padded with zeros.
struct Vec3Blocks {
  std::vector<double> data;

  static constexpr std::size_t slot(std::size_t k) { return k / kLanes * 3 * kLanes + k % kLanes; }
  static constexpr std::size_t interaction(std::size_t slot) {  // the inverse of slot
    return slot / (3 * kLanes) * kLanes + slot % kLanes;
  }
  static Vec3 at_slot(const double* data, std::size_t slot) {
    const double* const x = data + slot;
    return {x[0], x[kLanes], x[2 * kLanes]};
  }
  Vec3 operator[](std::size_t k) const { return at_slot(data.data(), slot(k)); }
  void set(std::size_t k, const Vec3& v) {
    double* const x = data.data() + slot(k);
    x[0] = v.x;
    x[kLanes] = v.y;
    x[2 * kLanes] = v.z;
  }
  void resize(std::size_t m) { data.resize(link_blocks(m) * 3 * kLanes, 0.0); }
  std::size_t blocks() const { return data.size() / (3 * kLanes); }
};

struct InteractionList {
  InteractionLayout layout;  // set by the first add<Model>, or given
  std::vector<std::uint32_t> a, b;
  // Block j of each: its rows, field by field (the constants never change once added). The last
  // block is padded with zeros (zero flags: state 0).
  std::vector<double> constant_blocks;
  std::vector<double> history_values;
  std::vector<std::uint8_t> history_flags;
  Vec3Blocks force_b, torque_a, torque_b;  // actions of the last evaluation

  InteractionList() = default;
  explicit InteractionList(const InteractionLayout& l) : layout(l) {}

  std::size_t size() const { return a.size(); }
  void clear();
  // The state of interaction k (its history's first flag; 0: the pair does not interact).
  std::uint8_t state(std::size_t k) const { return history_flags[flag_index(k)]; }
  std::uint8_t& state(std::size_t k) { return history_flags[flag_index(k)]; }
  BlockRows rows(std::size_t j);
  template <class Model>
  BlockRows rows(std::size_t j);  // the same, with Model's layout known to the compiler

  // A new interaction at the end, its constants and history zero, and its actions.
  void add_pair(std::uint32_t ia, std::uint32_t ib);
  void reserve(std::size_t m);  // room for m interactions
  // Interaction k of `from` (a list of the same layout) at the end: its constants and history
  // copied, its actions zero.
  void append(const InteractionList& from, std::size_t k);

  template <class Model>
  typename Model::Constants constants(std::size_t k) const;
  template <class Model>
  typename Model::History history(std::size_t k) const;
  template <class Model>
  void set_constants(std::size_t k, const typename Model::Constants& c);
  template <class Model>
  void set_history(std::size_t k, const typename Model::History& h);
  template <class Model>
  void add(std::uint32_t ia, std::uint32_t ib, const typename Model::Constants& c, const typename Model::History& h) {
    use_layout(layout_of<Model>());
    add_pair(ia, ib);
    set_constants<Model>(size() - 1, c);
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
typename Model::Constants InteractionList::constants(std::size_t k) const {
  constexpr InteractionLayout L = layout_of<Model>();
  typename Model::Constants c;
  detail::RowReader read{constant_blocks.data() + k / kLanes * L.constants * kLanes, nullptr, k % kLanes};
  Model::constant_fields(c, read);
  return c;
}

template <class Model>
void InteractionList::set_constants(std::size_t k, const typename Model::Constants& c) {
  constexpr InteractionLayout L = layout_of<Model>();
  detail::RowWriter write{constant_blocks.data() + k / kLanes * L.constants * kLanes, nullptr, k % kLanes};
  Model::constant_fields(c, write);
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
BlockRows InteractionList::rows(std::size_t j) {
  constexpr InteractionLayout L = layout_of<Model>();
  return {constant_blocks.data() + j * L.constants * kLanes, history_values.data() + j * L.values * kLanes,
          history_flags.data() + j * L.flags * kLanes,   force_b.data.data() + 3 * kLanes * j,
          torque_a.data.data() + 3 * kLanes * j,         torque_b.data.data() + 3 * kLanes * j};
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
