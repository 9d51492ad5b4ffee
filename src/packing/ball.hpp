// A sphere as a value: centre and radius (m).
#pragma once
#include "core/vec3.hpp"

namespace cdem::packing {

struct Ball {
  Vec3 c;
  double r = 0;
};

// Surface-to-surface distance (negative when they overlap).
inline double gap(const Ball& a, const Ball& b) { return norm(a.c - b.c) - a.r - b.r; }

}  // namespace cdem::packing
