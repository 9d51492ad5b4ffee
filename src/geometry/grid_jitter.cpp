#include "geometry/grid_jitter.hpp"

#include <cmath>

#include "core/random.hpp"

namespace cdem {

void jitter_grid_nodes(TetMesh& mesh, const std::array<double, 3>& size, const std::array<long, 3>& cells,
                       double amplitude, std::uint64_t seed) {
  Uniform uniform(seed);
  for (Vec3& p : mesh.nodes)
    for (int k = 0; k < 3; ++k) {
      const double cell = size[k] / static_cast<double>(cells[k]);
      const double move = amplitude * cell * uniform(-1.0, 1.0);  // drawn for every coordinate: same stream
      const bool on_face = std::abs(p[k]) < 1e-9 * cell || std::abs(p[k] - size[k]) < 1e-9 * cell;
      if (!on_face) p[k] += move;
    }
}

}  // namespace cdem
