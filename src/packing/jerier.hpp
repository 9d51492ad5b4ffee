// The Jerier tetrahedral-mesh sphere packing (docs/model.md 3; Jerier et al. 2009, Granular Matter 11:43):
// spheres on the nodes and edges of a tet mesh, then spheres tangent to four neighbours at trial
// points on the faces and in the tets, a boundary treatment with virtual spheres, and Delaunay
// densification. Deterministic: the same mesh, options and seed give the same packing, bit for bit
// (on one build); the seed only enters the random radii of step 4 (edges longer than 8 rmax).
//
// Guarantees: radii in [rmin, rmax]; no two spheres overlap by more than overlap_tolerance * rmin;
// every centre is in the union of the tets and every sphere is within the boundary triangles up to
// the same tolerance or, given the true surface of a curved specimen (geometry/mesher.hpp), every
// centre and every sphere inside that surface up to the same tolerance.
//
// Readings of docs/model.md 3 (each is documented where it is implemented):
//  - The virtual spheres (radius 100 L, tangent to each boundary face at its centroid; given a
//    true surface, to the plane parallel to the face through the surface's point nearest that
//    centroid) take part in every four-contact placement (steps 7-11), one per boundary plane near
//    the trial point; those within virtual_first of it come first, farther ones rank by gap with
//    the real spheres.
//  - The acceptance rules apply to the four-contact sphere; an accepted sphere is then fitted
//    exactly inside the boundary triangles by step 10's push-and-shrink (it stays inside the
//    accepted sphere), because a virtual sphere departs from its plane by rho^2 / (2 * 100 L),
//    far more than the overlap tolerance. Step 10 pushes by the exact overlap with the boundary.
//  - Both positive roots of the tangent-sphere quadratic are tried, the smaller first.
//  - Step 5: a sphere that would fall below rmin is deleted instead, its partner keeps its radius.
//  - Step 11: a void's trial point is the centre of the sphere tangent to its four spheres when
//    that lies inside their tet, else the tet's centroid; the fallback sphere is capped at rmax.
//    A pass that adds nothing ends the passes (the next one would be identical). The targets (count,
//    solid fraction in the probe or in the whole mesh) are checked after every sphere added, so the
//    densification stops at the first sphere that reaches one, not at the end of its pass.
#pragma once
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "geometry/surface_mesh.hpp"
#include "geometry/tet_mesh.hpp"
#include "packing/sphere_packing.hpp"

namespace cdem {

struct JerierOptions {
  double radius_ratio = 3.0;        // R = rmax / rmin
  double rapp = 1.0 / 8.0;          // r_mean = rapp * L (L: the mean edge length)
  std::uint64_t seed = 1;           // the random radii of step 4 (mt19937_64)
  double overlap_tolerance = 1e-4;  // allowed overlap, in units of rmin
  double gap_max = 1.0;             // step 6: reject a sphere whose four gaps all exceed this, in units of rmin
  double virtual_radius = 100.0;    // radius of the virtual boundary spheres, in units of L
  int nearest = 9;                  // step 6: combinations of 4 from this many nearest neighbours
  int combinations = 15;            // step 6: at most this many combinations per trial point
  double neighbour_reach = 2.0;     // step 6: neighbours within this surface distance, in units of rmax
  double virtual_first = 1.0;       // step 6: virtual spheres this close go first, in units of rmax
  bool boundary_before_fill = false;  // apply the push-and-shrink of step 10 right after step 5 too
  bool densify = true;              // step 11
  int max_densify_passes = 20;
  double min_void = 0.05;           // step 11: voids larger than this fraction of an rmin sphere
  bool densify_fallback = true;     // step 11: grow a sphere at the point when four contacts fail
  std::size_t target_count = 0;     // step 11: stop at this many spheres (0: none)
  double target_compactness = 0;    // step 11: stop at this solid fraction in the probe sphere (0: none;
                                    // no effect when the box centre is outside the mesh: no probe)
  double target_volume_compactness = 0;  // step 11: stop at this solid fraction of the mesh volume (0: none)
  bool skip_unchanged_voids = true; // step 11: skip a void that failed before when nothing was added
                                    // near it since (exact: the same packing, faster; false to check)
};

struct PackingStage {
  std::string name;     // nodes, edges, overlaps, faces, tet_centres, tet_vertices, boundary, densify
  std::size_t count;    // spheres after the stage
  double seconds;       // wall time of the stage
  double compactness;   // sum of sphere volumes / mesh volume after the stage
};

struct PackingStats {
  double mean_edge = 0;              // L (m)
  double rmin = 0, rmax = 0;         // the radius bounds used (m)
  double rmean_target = 0;           // rapp * L (m)
  double rmean = 0;                  // mean radius of the packing (m)
  double radius_min = 0, radius_max = 0;  // extreme radii of the packing (m)
  double mesh_volume = 0, solid_volume = 0, compactness = 0;  // mesh_volume: the domain's (the true surface's if given)
  double probe_compactness = 0;      // solid fraction in the probe sphere (centre of the box)
  double seconds = 0;                // total
  std::vector<PackingStage> stages;
  std::size_t edge_radius_draws = 0;        // step 4 radii drawn at random
  std::size_t overlap_deleted = 0;          // step 5
  std::size_t boundary_pushed = 0, boundary_deleted = 0, boundary_refilled = 0;  // step 10
  std::vector<std::size_t> densify_added;   // step 11, per pass
  std::size_t trials = 0, grown = 0;        // trial points tried; spheres placed by the fallback

  const PackingStage* stage(const std::string& name) const {
    for (const PackingStage& s : stages)
      if (s.name == name) return &s;
    return nullptr;
  }
};

// Throws InputError for an invalid mesh (no tet, a tet not positively oriented) or options.
SpherePacking jerier_packing(const TetMesh& mesh, const JerierOptions& options, PackingStats* stats = nullptr);

// The same within the true surface (closed, outward; empty: the tets' boundary, as above): the
// trial points and the virtual spheres' faces still come from the tets, but the inside test, the
// push-and-shrink and the distances are against the true surface (packing/domain.hpp), and the
// volume (compactness, targets) is the one it encloses. Throws InputError too for a true surface
// that is not closed.
SpherePacking jerier_packing(const TetMesh& mesh, const SurfaceMesh& true_surface, const JerierOptions& options,
                             PackingStats* stats = nullptr);

}  // namespace cdem
