// ParaView files: VTK XML UnstructuredGrid (.vtu) of spheres (vertex cells) and optional links
// (line cells), with per-sphere fields; and the .pvd collection of a time series.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "core/vec3.hpp"

namespace cdem {

struct VtuFields {
  std::vector<std::pair<std::string, const std::vector<double>*>> scalars;
  std::vector<std::pair<std::string, const std::vector<Vec3>*>> vectors;
};

// The .vtu text; `links` become line cells after the sphere vertices. Written atomically by the caller.
std::string particles_vtu(const std::vector<Vec3>& centres, const VtuFields& fields,
                          const std::vector<std::array<std::uint32_t, 2>>& links = {});

// A .pvd collection: (time, file relative to the .pvd) pairs.
std::string pvd_collection(const std::vector<std::pair<double, std::string>>& steps);

}  // namespace cdem
