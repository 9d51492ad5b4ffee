#include "lab/specimen_mesh.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "core/pair_search.hpp"
#include "geometry/mesh_topology.hpp"
#include "geometry/mesher.hpp"
#include "geometry/point_triangle.hpp"
#include "packing/jerier.hpp"

namespace cdem {
namespace {

// Distance from each sphere centre to the nearest boundary triangle, computed out to `reach`
// (infinity beyond: a DE that deep is interior for every measure).
std::vector<double> distance_to_boundary(const SpherePacking& p, const TetMesh& mesh, double reach) {
  const auto faces = boundary_faces(mesh);
  std::vector<Vec3> centroid(faces.size());
  double face_reach = 0;
  for (std::size_t f = 0; f < faces.size(); ++f) {
    const auto& v = faces[f].nodes;
    centroid[f] = (mesh.nodes[v[0]] + mesh.nodes[v[1]] + mesh.nodes[v[2]]) / 3.0;
    for (int k = 0; k < 3; ++k) face_reach = std::max(face_reach, norm(mesh.nodes[v[k]] - centroid[f]));
  }
  const std::vector<double> reach_of(p.size(), reach + face_reach);
  const auto near = points_within(centroid, p.centre, reach_of);
  std::vector<double> out(p.size(), INFINITY);
  for (std::size_t i = 0; i < p.size(); ++i)
    for (std::uint32_t f : near[i]) {
      const auto& v = faces[f].nodes;
      const double d = point_triangle_distance(p.centre[i], mesh.nodes[v[0]], mesh.nodes[v[1]], mesh.nodes[v[2]]);
      if (d <= reach) out[i] = std::min(out[i], d);
    }
  return out;
}

}  // namespace

MeshedPacking pack_meshed_specimen(const SpecimenConfig& s, std::vector<std::pair<std::string, double>>& seconds) {
  auto t0 = std::chrono::steady_clock::now();
  const TetMesh mesh = mesh_specimen(s);
  seconds.emplace_back("mesh", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  JerierOptions options;
  options.radius_ratio = s.radius_ratio;
  options.seed = s.seed;
  options.target_volume_compactness = s.target_compactness;
  MeshedPacking out;
  out.packing = jerier_packing(mesh, options, &out.stats);
  for (const PackingStage& stage : out.stats.stages) seconds.emplace_back("packing_" + stage.name, stage.seconds);
  out.volume = total_volume(mesh);
  t0 = std::chrono::steady_clock::now();
  // The coordination profile reaches twice the interior depth (2 rmax): a little beyond is enough.
  out.surface_distance = distance_to_boundary(out.packing, mesh, 5 * out.stats.rmax);
  seconds.emplace_back("surface", std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count());
  return out;
}

}  // namespace cdem
