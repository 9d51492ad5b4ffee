#include "lab/specimen_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "geometry/mesh_topology.hpp"
#include "geometry/mesher.hpp"
#include "geometry/surface_tree.hpp"
#include "packing/jerier.hpp"

namespace cdem {
namespace {

// Distance from each sphere centre to the specimen's surface (the true surface of a curved
// specimen, else the tet mesh's boundary), computed out to `reach` (infinity beyond: a DE that
// deep is interior for every measure).
std::vector<double> distance_to_boundary(const SpherePacking& p, const SurfaceMesh& surface, double reach) {
  const SurfaceTree tree(surface, "the specimen's surface");
  std::vector<double> out(p.size(), INFINITY);
  for (std::size_t i = 0; i < p.size(); ++i)
    if (const auto n = tree.nearest(p.centre[i], reach)) out[i] = std::abs(n->distance);
  return out;
}

}  // namespace

MeshedPacking pack_meshed_specimen(const SpecimenConfig& s, std::vector<std::pair<std::string, double>>& seconds) {
  auto t0 = std::chrono::steady_clock::now();
  const MeshedGeometry geometry = mesh_specimen_geometry(s);
  seconds.emplace_back("mesh", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  JerierOptions options;
  options.radius_ratio = s.radius_ratio;
  options.seed = s.seed;
  options.target_volume_compactness = s.target_compactness;
  MeshedPacking out;
  out.packing = jerier_packing(geometry.mesh, geometry.true_surface, options, &out.stats);
  for (const PackingStage& stage : out.stats.stages) seconds.emplace_back("packing_" + stage.name, stage.seconds);
  out.volume = out.stats.mesh_volume;
  t0 = std::chrono::steady_clock::now();
  // The coordination profile reaches twice the interior depth (2 rmax): a little beyond is enough.
  const bool faceted = geometry.true_surface.empty();  // the tets' boundary is the surface
  const SurfaceMesh boundary = faceted ? boundary_surface(geometry.mesh) : SurfaceMesh{};
  out.surface_distance =
      distance_to_boundary(out.packing, faceted ? boundary : geometry.true_surface, 5 * out.stats.rmax);
  seconds.emplace_back("surface", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return out;
}

}  // namespace cdem
