// How an interaction model's records are laid out in memory. A model lists the fields of its
// stored constants and of its history with a visitor (stored_fields, history_fields); the solver stores
// each field of a block of kLanes interactions as rows of kLanes consecutive values, lane i for the
// block's interaction i, so that the eight-at-once code reads or writes a field with one vector
// instruction. A Vec3 takes three value rows (x, y, z), a double one value row, and an enumeration
// one flag row (a byte). The first flag of every history is the interaction's state, and state 0
// means the pair does not interact (an apart candidate): a zeroed history is the default one.
#pragma once
#include <cstddef>
#include <cstdint>
#include <type_traits>

#include "core/lane_count.hpp"
#include "core/vec3.hpp"

namespace cdem {

// The rows of one block of kLanes interactions: what a model's eight-at-once code works on.
struct BlockRows {
  const double* constants;
  double* values;
  std::uint8_t* flags;                 // flag row 0: the states
  double *force_b, *torque_a, *torque_b;  // the actions, three rows each (x, y, z)
};

// Rows per interaction record.
struct FieldCount {
  std::size_t values = 0, flags = 0;
};

namespace detail {

template <class T>
concept FlagField = std::is_enum_v<T> || std::is_same_v<T, std::uint8_t>;

struct RowCounter {
  FieldCount n;
  constexpr void operator()(const Vec3&) { n.values += 3; }
  constexpr void operator()(const double&) { n.values += 1; }
  template <FlagField E>
  constexpr void operator()(const E&) {
    n.flags += 1;
  }
};

// Reads lane `lane` of consecutive rows into the fields visited.
struct RowReader {
  const double* value;
  const std::uint8_t* flag;
  std::size_t lane;
  void operator()(Vec3& x) {
    for (int c = 0; c < 3; ++c, value += kLanes) x[c] = value[lane];
  }
  void operator()(double& x) {
    x = value[lane];
    value += kLanes;
  }
  template <FlagField E>
  void operator()(E& x) {
    x = static_cast<E>(flag[lane]);
    flag += kLanes;
  }
};

// Writes the fields visited into lane `lane` of consecutive rows.
struct RowWriter {
  double* value;
  std::uint8_t* flag;
  std::size_t lane;
  void operator()(const Vec3& x) {
    for (int c = 0; c < 3; ++c, value += kLanes) value[lane] = x[c];
  }
  void operator()(const double& x) {
    value[lane] = x;
    value += kLanes;
  }
  template <FlagField E>
  void operator()(const E& x) {
    flag[lane] = static_cast<std::uint8_t>(x);
    flag += kLanes;
  }
};

}  // namespace detail

template <class Model>
constexpr FieldCount constant_rows() {
  typename Model::Stored c{};
  detail::RowCounter count;
  Model::stored_fields(c, count);
  return count.n;
}

template <class Model>
constexpr FieldCount history_rows() {
  typename Model::History h{};
  detail::RowCounter count;
  Model::history_fields(h, count);
  return count.n;
}

}  // namespace cdem
