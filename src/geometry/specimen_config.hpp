// The specimen's settings (case section `specimen`): its shape and mesh (geometry), its packing and
// its links (the packing and assembly stages read the rest). The input stage parses them.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>

#include "core/enum_names.hpp"

namespace cdem {

enum class SpecimenShape : std::uint8_t { box, cylinder, mesh, packing };
template <>
struct EnumNames<SpecimenShape> {
  static constexpr std::array<std::string_view, 4> names = {"box", "cylinder", "mesh", "packing"};
};

// How a box is meshed: a grid of cells of six tetrahedra, or Gmsh's Delaunay mesh.
enum class BoxMesh : std::uint8_t { structured, unstructured };
template <>
struct EnumNames<BoxMesh> {
  static constexpr std::array<std::string_view, 2> names = {"structured", "unstructured"};
};

// Which DEs the target coordination counts. Surface DEs lack the neighbours beyond the surface: a
// count over every DE drives lambda up until the interior carries about 14 links (docs/model.md 1.2).
enum class CoordinationCount : std::uint8_t {
  interior,  // Z over the DEs whose centre is more than interior_depth from the surface (the default)
  all,       // Z = 2 N_links / N_DE over every DE
};
template <>
struct EnumNames<CoordinationCount> {
  static constexpr std::array<std::string_view, 2> names = {"interior", "all"};
};

// The skin: DEs nearer the surface than 2 rmax. Linked: two skin DEs are also linked when within
// both their own Z-th nearest neighbours.
enum class SkinLinks : std::uint8_t { bare, linked };
template <>
struct EnumNames<SkinLinks> {
  static constexpr std::array<std::string_view, 2> names = {"bare", "linked"};
};

struct SpecimenConfig {
  SpecimenShape shape = SpecimenShape::box;
  std::array<double, 3> size{0.45, 0.20, 0.20};  // box: x (loading axis), y, z; m
  double diameter = 0.16;                       // cylinder, m
  double height = 0.32;                         // cylinder (along x), m
  std::string file;                             // mesh or packing file, resolved against the case folder
  double tets_per_width = 4;                    // mesh density across the smallest width
  std::optional<double> element_size;           // m; overrides tets_per_width when given
  BoxMesh box_mesh = BoxMesh::structured;       // box only
  double mesh_jitter = 0.15;                    // structured box: nodes moved by up to this fraction of a cell,
                                                // drawn from the seed (geometry/grid_jitter.hpp)
  double radius_ratio = 3;                      // rmax / rmin
  double target_compactness = 0.615;            // densification stops at this DE volume / specimen volume (0: none);
                                                // 0.615 gives the paper's reference prism (about 8 600 DEs at 0.60)
  double platen_thickness = 0.025;              // m, DEs within this distance of each x end
  double coordination = 12;                     // target mean number of links per counted DE
  CoordinationCount coordination_over = CoordinationCount::interior;
  SkinLinks skin = SkinLinks::linked;  // the least size and resolution effect (docs/physics-notes.md "The skin")
  std::uint64_t seed = 1;
  double max_particles = 2e6;                   // a mesh whose packing is estimated above this is refused
};

}  // namespace cdem
