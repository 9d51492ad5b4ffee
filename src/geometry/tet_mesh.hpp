// A tetrahedral mesh of the specimen: the output of the geometry stage, the input of the packing.
#pragma once
#include <array>
#include <cstdint>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

struct TetMesh {
  std::vector<Vec3> nodes;                          // m
  std::vector<std::array<std::uint32_t, 4>> tets;   // node indices, positively oriented (volume > 0)
};

// One triangle of the boundary (a face owned by a single tet), oriented with its normal outward.
struct BoundaryFace {
  std::array<std::uint32_t, 3> nodes;
  std::uint32_t tet;  // the tet that owns it
};

}  // namespace cdem
