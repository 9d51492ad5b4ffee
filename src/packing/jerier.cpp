// The orchestration of docs/model.md 3: radii (step 2), mesh spheres (3-5), trial points on faces and in
// tets (7-9) placed by four contacts (6), boundary (10) and densification (11).
#include "packing/jerier.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <string>
#include <utility>

#include "core/error.hpp"
#include "packing/boundary.hpp"
#include "packing/densify.hpp"
#include "packing/mesh_spheres.hpp"
#include "packing/void_volume.hpp"

namespace cdem {

namespace {

void validate(const JerierOptions& o) {
  const auto require = [](bool ok, const std::string& what) {
    if (!ok) throw InputError("packing: " + what);
  };
  require(o.radius_ratio >= 1 && std::isfinite(o.radius_ratio), "radius_ratio must be >= 1");
  require(o.rapp > 0 && std::isfinite(o.rapp), "rapp must be > 0");
  require(o.overlap_tolerance >= 0 && o.overlap_tolerance < 1, "overlap_tolerance must be in [0, 1) (units of rmin)");
  require(o.gap_max >= 0, "gap_max must be >= 0");
  require(o.virtual_radius >= 1, "virtual_radius must be >= 1 (units of the mean edge)");
  require(o.nearest >= 4, "nearest must be >= 4");
  require(o.combinations >= 1, "combinations must be >= 1");
  require(o.neighbour_reach > 0, "neighbour_reach must be > 0");
  require(o.virtual_first >= 0, "virtual_first must be >= 0");
  require(o.max_densify_passes >= 0, "max_densify_passes must be >= 0");
  require(o.min_void >= 0, "min_void must be >= 0");
  require(o.target_compactness >= 0 && o.target_compactness < 1, "target_compactness must be in [0, 1)");
  require(o.target_volume_compactness >= 0 && o.target_volume_compactness < 1,
          "target_volume_compactness must be in [0, 1)");
}

class StageClock {
 public:
  StageClock(const packing::SphereGrid& grid, double mesh_volume, PackingStats& stats)
      : grid_(grid), volume_(mesh_volume), stats_(stats), start_(now()), last_(start_) {}
  void end(const char* name) {
    const auto t = now();
    stats_.stages.push_back(
        {name, grid_.count(), std::chrono::duration<double>(t - last_).count(), grid_.solid_volume() / volume_});
    last_ = t;
  }
  double total() const { return std::chrono::duration<double>(now() - start_).count(); }

 private:
  static std::chrono::steady_clock::time_point now() { return std::chrono::steady_clock::now(); }
  const packing::SphereGrid& grid_;
  double volume_;
  PackingStats& stats_;
  std::chrono::steady_clock::time_point start_, last_;
};

// The probe of the solid fraction: the largest sphere inside the mesh around its box centre
// (shrunk by 10% and by 2 rmax so that boundary layering does not count).
packing::Ball make_probe(const packing::MeshInfo& info, const packing::Domain& domain, double rmax) {
  const Vec3 centre = (info.lo + info.hi) * 0.5;
  if (!domain.contains(centre)) return {centre, 0};
  const double far = norm(info.hi - info.lo);
  const auto nb = domain.nearest_boundary(centre, far);
  const double r = nb ? 0.9 * nb->distance - 2 * rmax : 0;
  return {centre, r > 0 ? r : 0};
}

}  // namespace

SpherePacking jerier_packing(const TetMesh& mesh, const JerierOptions& options, PackingStats* stats_out) {
  return jerier_packing(mesh, SurfaceMesh{}, options, stats_out);
}

SpherePacking jerier_packing(const TetMesh& mesh, const SurfaceMesh& true_surface, const JerierOptions& options,
                             PackingStats* stats_out) {
  using namespace packing;
  validate(options);
  PackingStats stats;
  const MeshInfo info = analyse_mesh(mesh);
  const double volume = true_surface.empty() ? info.volume : enclosed_volume(true_surface);

  // Step 2: radii.
  const double L = info.mean_edge;
  RadiusBounds r;
  r.rmean = options.rapp * L;
  r.rmin = 2 * r.rmean / (options.radius_ratio + 1);
  r.rmax = options.radius_ratio * r.rmin;
  stats.mean_edge = L;
  stats.rmin = r.rmin;
  stats.rmax = r.rmax;
  stats.rmean_target = r.rmean;
  stats.mesh_volume = volume;

  const Domain domain(mesh, info, options.virtual_radius * L, 2 * r.rmax, true_surface);
  const Vec3 pad{2 * r.rmax, 2 * r.rmax, 2 * r.rmax};
  SphereGrid grid(info.lo - pad, info.hi + pad, 2 * r.rmax);
  PlacementRules rules;
  rules.rmin = r.rmin;
  rules.rmax = r.rmax;
  rules.tol = options.overlap_tolerance * r.rmin;
  rules.gap_max = options.gap_max * r.rmin;
  rules.reach = options.neighbour_reach * r.rmax;
  rules.virtual_first = options.virtual_first * r.rmax;
  rules.nearest = options.nearest;
  rules.combinations = options.combinations;
  Placer placer(grid, domain, rules);
  StageClock clock(grid, volume, stats);

  // Steps 3-5.
  add_node_spheres(grid, mesh, info, r);
  clock.end("nodes");
  Uniform uniform(options.seed);
  stats.edge_radius_draws = add_edge_spheres(grid, mesh, info, r, uniform);
  clock.end("edges");
  stats.overlap_deleted = remove_overlaps(grid, r.rmin);
  if (options.boundary_before_fill) {
    const BoundaryResult b = treat_boundary(grid, domain, placer, false);
    stats.boundary_pushed += b.pushed;
    stats.boundary_deleted += b.deleted;
  }
  clock.end("overlaps");

  // Step 7: faces, at the centroid of their three edge spheres (the edge midpoints).
  for (const auto& f : info.faces) {
    const Vec3 &a = mesh.nodes[f[0]], &b = mesh.nodes[f[1]], &c = mesh.nodes[f[2]];
    placer.place(((a + b) * 0.5 + (b + c) * 0.5 + (c + a) * 0.5) / 3.0, false);
  }
  clock.end("faces");
  // Step 8: tet centroids.
  for (const auto& t : mesh.tets)
    placer.place((mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]] + mesh.nodes[t[3]]) / 4.0, false);
  clock.end("tet_centres");
  // Step 9: four points per tet, a third of the way from the centroid to each vertex.
  for (const auto& t : mesh.tets) {
    const Vec3 g = (mesh.nodes[t[0]] + mesh.nodes[t[1]] + mesh.nodes[t[2]] + mesh.nodes[t[3]]) / 4.0;
    for (std::uint32_t v : t) placer.place(g + (mesh.nodes[v] - g) / 3.0, false);
  }
  clock.end("tet_vertices");

  // Step 10.
  const BoundaryResult b = treat_boundary(grid, domain, placer, true);
  stats.boundary_pushed += b.pushed;
  stats.boundary_deleted += b.deleted;
  stats.boundary_refilled = b.refilled;
  clock.end("boundary");

  // Step 11.
  DensifyOptions d;
  d.max_passes = options.densify ? options.max_densify_passes : 0;
  d.min_void = options.min_void * ball_volume(r.rmin);
  d.fallback = options.densify_fallback;
  d.skip_unchanged = options.skip_unchanged_voids;
  d.target_count = options.target_count;
  d.target_compactness = options.target_compactness;
  d.target_volume_compactness = options.target_volume_compactness;
  d.probe = make_probe(info, domain, r.rmax);
  d.volume = volume;
  for (const DensifyPass& p : densify(grid, placer, d)) stats.densify_added.push_back(p.added);
  clock.end("densify");

  SpherePacking out = grid.packing();
  stats.seconds = clock.total();
  stats.trials = placer.counters.trials;
  stats.grown = placer.counters.grown;
  stats.solid_volume = grid.solid_volume();
  stats.compactness = stats.solid_volume / volume;
  stats.probe_compactness = probe_compactness(grid, d.probe);
  if (out.size() > 0) {
    double sum = 0;
    stats.radius_min = out.radius[0];
    stats.radius_max = out.radius[0];
    for (double x : out.radius) {
      sum += x;
      stats.radius_min = std::min(stats.radius_min, x);
      stats.radius_max = std::max(stats.radius_max, x);
    }
    stats.rmean = sum / static_cast<double>(out.size());
  }
  if (stats_out) *stats_out = std::move(stats);
  return out;
}

}  // namespace cdem
