// Cohesive links from a packing (docs/model.md 1.2): lambda found by bisection so that the mean
// coordination number reaches its target, each link with its stress-free distance (the model
// turns it into the link's constants), and the two platen groups at the ends of the loading axis x.
#pragma once
#include <array>
#include <cstdint>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/specimen_config.hpp"
#include "packing/sphere_packing.hpp"

namespace cdem {

struct AssemblyOptions {
  double coordination = 12;         // target mean number of links per counted DE (sets lambda)
  CoordinationCount coordination_over = CoordinationCount::interior;
  double interior_depth = 2;        // in units of the largest radius: interior DEs lie deeper than this
  bool link_skin = false;           // also link two skin DEs within both their own Z-th nearest neighbours
  double platen_thickness = 0.025;  // m: DEs whose centre lies within this of an x end
  double specimen_volume = 0;       // m^3, for the compactness; 0: the spheres' bounding box
  std::vector<double> surface_distance;  // m, from each DE's centre (input order) to the specimen's
                                         // surface; empty: to the faces of the spheres' bounding box
};

// Mean coordination of the DEs whose centre lies at a distance in [from, to) of the surface.
struct CoordinationBand {
  double from = 0, to = 0;  // m
  std::size_t particles = 0;
  double coordination = 0;  // mean links per DE of the band (0 when empty)
};

enum PlatenGroup : std::uint8_t { specimen_group = 0, platen_low_x = 1, platen_high_x = 2 };

struct Assembly {
  SpherePacking spheres;                             // renumbered along a Z-order curve (memory locality)
  std::vector<std::uint32_t> source_index;          // position of each DE in the packing given
  std::vector<std::array<std::uint32_t, 2>> links;  // a < b, sorted
  std::vector<double> link_distance;                 // D_init of each link: its stress-free distance, m
  std::vector<std::uint8_t> group;                   // PlatenGroup of each DE
  double lambda = 1;                                 // interaction coefficient reached (>= 1)
  CoordinationCount coordination_over = CoordinationCount::interior;  // the count lambda was set on
  double coordination = 0;                           // 2 N_links / N_DE, all DEs
  double coordination_interior = 0;                  // mean links of the interior DEs
  std::size_t interior_particles = 0;                // DEs deeper than interior_depth
  std::vector<CoordinationBand> coordination_profile;  // bands of distance to the surface, outward in
  Vec3 box_min, box_max;                             // bounding box of the spheres (surfaces included)
  double specimen_volume = 0;                        // m^3 (the mesh's, or the bounding box's)
  double compactness = 0;                            // solid volume / specimen volume
  std::vector<double> surface_distance;              // m, from each DE's centre to the surface
  std::vector<bool> near_surface;                    // DEs within interior_depth of the surface (left
                                                     // out of the interior count and the strain fit)
  double volume() const;
};

// Frees the links' arrays (links, link_distance) of an assembly whose links a solver holds and
// no other will need: 16 bytes a link.
void release_links(Assembly& assembly);

// Throws InputError when the packing is empty, has a non-positive radius, has no interior DE to
// count, or cannot reach the coordination with lambda <= 3.
Assembly assemble(const SpherePacking& packing, const AssemblyOptions& options);


}  // namespace cdem
