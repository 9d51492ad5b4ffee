// A sphere packing: centres and radii (m). The output of the packing stage and the input of the
// assembly, whether generated from a mesh or read from a `x,y,z,r` file.
#pragma once
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

struct SpherePacking {
  std::vector<Vec3> centre;
  std::vector<double> radius;
  std::size_t size() const { return centre.size(); }
};

// The same spheres, bit for bit, in the same order.
inline bool same_spheres(const SpherePacking& a, const SpherePacking& b) { return a.centre == b.centre && a.radius == b.radius; }

}  // namespace cdem
