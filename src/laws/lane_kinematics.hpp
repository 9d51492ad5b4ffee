// The kinematics of a block of kLanes pairs, gathered from the particles' arrays for a model's
// eight-at-once code, and the row loads and masked stores that code works with.
#pragma once
#include <cstdint>

#include "core/lanes.hpp"
#include "laws/pair.hpp"

namespace cdem {

// The particles' arrays a law reads, and the pairs of one block (a[i], b[i] for lane i).
struct BlockPairs {
  const Vec3 *position, *velocity, *angular_velocity;
  const double* radius;
  const std::uint32_t *a, *b;
  double dt;
};

inline PairKinematicsOf<Lanes> load_kinematics(const BlockPairs& p) {
  static_assert(sizeof(Vec3) == 3 * sizeof(double));
  const auto vec3 = [](const Vec3* v, const std::uint32_t* index) {
    return vec3_of(load_columns<3, 3>(&v[0].x, index));
  };
  return {vec3(p.position, p.a),
          vec3(p.position, p.b),
          load_columns<1, 1>(p.radius, p.a)[0],
          load_columns<1, 1>(p.radius, p.b)[0],
          vec3(p.velocity, p.a),
          vec3(p.velocity, p.b),
          vec3(p.angular_velocity, p.a),
          vec3(p.angular_velocity, p.b),
          p.dt};
}

// A row: kLanes consecutive doubles; three consecutive rows: a Vec3 of the block.
inline Lanes load_row(const double* row) { return Lanes(row, stdx::element_aligned); }
inline Vec3Lanes load_rows(const double* rows) {
  return {load_row(rows), load_row(rows + kLanes), load_row(rows + 2 * kLanes)};
}
// Lanes `keep` of x into the row(s) at d: masked vector stores.
inline void store_row(double* d, const Lanes& x, const LaneMask& keep) {
  stdx::where(keep, x).copy_to(d, stdx::element_aligned);
}
inline void store_rows(double* d, const Vec3Lanes& x, const LaneMask& keep) {
  store_row(d, x.x, keep);
  store_row(d + kLanes, x.y, keep);
  store_row(d + 2 * kLanes, x.z, keep);
}

}  // namespace cdem
