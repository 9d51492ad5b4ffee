#include "geometry/mesher.hpp"

#include <algorithm>
#include <array>
#include <cctype>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <string>
#include <utility>
#include <vector>

#include <fmt/format.h>
#include <gmsh.h>

#include "core/error.hpp"
#include "geometry/cad_surface.hpp"
#include "geometry/gmsh_session.hpp"
#include "geometry/grid_jitter.hpp"
#include "geometry/mesh_topology.hpp"

#if defined(__SANITIZE_ADDRESS__)
#define CDEM_LSAN_SUPPRESSIONS 1
#elif defined(__has_feature)
#if __has_feature(address_sanitizer)
#define CDEM_LSAN_SUPPRESSIONS 1
#endif
#endif
#ifdef CDEM_LSAN_SUPPRESSIONS
// Sanitizer builds only: Gmsh 4.8 (surface meshing of curved faces) and OpenCASCADE (STEP) keep
// a few hundred bytes past gmsh::finalize. Not ours to fix; LeakSanitizer is told to ignore
// allocations made inside those libraries (every program that meshes links this file).
extern "C" const char* __lsan_default_suppressions();
extern "C" const char* __lsan_default_suppressions() { return "leak:libgmsh.so\nleak:libTK\n"; }
#endif

namespace cdem {
namespace {

// A mesh of uniform size h has about kTetsPerCube tets per h^3 of volume (measured: 6); one
// estimated above kMaxTets is refused before meshing starts.
constexpr double kTetsPerCube = 6;
constexpr double kMaxTets = 2e7;
// The packing puts about this many DEs in each tet at radius ratio 3 (measured: 10.4 on the
// reference prism's grid, 9.4 at 7 tets per width): the DE count is estimated from the mesh.
constexpr double kParticlesPerTet = 10;
// The true surface is sized to depart from the CAD by this fraction of the mean edge L. Gmsh's
// triangles run a little longer than asked: 1.2e-3 L measured on the cylinder and the holed plate
// (tests/geometry/test_cad_surface.cpp), under 1 % of the packing's mean radius L / 8, small
// beside the 5 % that a sphere may cross the surface by.
constexpr double kSurfaceDeviation = 0.8e-3;

std::string lower(std::string s) {
  std::transform(s.begin(), s.end(), s.begin(), [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
  return s;
}

bool positive_finite(double v) { return std::isfinite(v) && v > 0; }

void require_positive(double v, const char* key, const char* what) {
  if (!positive_finite(v)) throw InputError(fmt::format("{}: expected a positive {} (m), got {}", key, what, v));
}

const char* size_key(const SpecimenConfig& s) {
  return s.element_size ? "specimen.element_size" : "specimen.tets_per_width";
}

}  // namespace

void check_particle_estimate(const SpecimenConfig& s, double tets, const std::string& what) {
  const double particles = kParticlesPerTet * tets;
  if (particles > s.max_particles)
    throw InputError(fmt::format("{}: the mesh of about {:.3g} tetrahedra would pack about {:.3g} DEs ({:g} per "
                                 "tetrahedron), above specimen.max_particles = {:.3g}: coarsen the mesh (a larger "
                                 "specimen.element_size or a smaller specimen.tets_per_width), or raise "
                                 "specimen.max_particles (about 1 kB of memory per DE)",
                                 what, tets, particles, kParticlesPerTet, s.max_particles));
}

namespace {

void check_tet_count(const SpecimenConfig& s, double volume, double h) {
  const double estimate = kTetsPerCube * volume / (h * h * h);
  if (estimate > kMaxTets)
    throw InputError(fmt::format("{}: an element size of {:.4g} m would make about {:.3g} tetrahedra (the limit is "
                                 "{:.3g}): give a larger specimen.element_size or a smaller specimen.tets_per_width",
                                 size_key(s), h, estimate, kMaxTets));
  check_particle_estimate(s, estimate, size_key(s));
}

// Refuses volume elements other than linear tetrahedra (they would leave holes in the volume).
void refuse_other_volume_elements(const std::string& source) {
  std::vector<int> types;
  gmsh::model::mesh::getElementTypes(types, 3);
  for (int type : types) {
    if (type == 4) continue;
    std::string name;
    int dim = 0, order = 0, n_nodes = 0, n_primary = 0;
    std::vector<double> local;
    gmsh::model::mesh::getElementProperties(type, name, dim, order, n_nodes, local, n_primary);
    throw InputError(fmt::format("{}: the volume mesh has elements of type '{}' (Gmsh type {}): cdem takes only "
                                 "linear (4-node) tetrahedra; mesh it with Mesh.ElementOrder = 1 and no "
                                 "recombination (Mesh.RecombineAll = 0)",
                                 source, name, type));
  }
}

// The linear tets of the current Gmsh model, nodes renumbered densely (in tag order, used nodes
// only), each tet positively oriented.
TetMesh extract_tets(const std::string& source) {
  std::vector<std::size_t> element_tags, element_nodes;
  gmsh::model::mesh::getElementsByType(4, element_tags, element_nodes);
  TetMesh mesh;
  mesh.nodes = renumber_nodes(element_nodes, source);
  mesh.tets.resize(element_tags.size());
  for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
    auto& tet = mesh.tets[t];
    for (std::size_t j = 0; j < 4; ++j) tet[j] = static_cast<std::uint32_t>(element_nodes[4 * t + j]);
    if (tet_volume(mesh, t) < 0) std::swap(tet[2], tet[3]);
  }
  return mesh;
}

// Meshes the volume(s) of the current model with the uniform element size h. This is the size the
// paper's "tets per width" refers to: its reference (4 across 0.20 m, h = 0.05 m) gives Gmsh a mean
// edge about 1.2 h, and a packing of about 9 000 spheres of 0.6 cm, as the paper's 8 630 of 0.58 cm
// (Table 7). Aiming the mean edge itself at h would double the sphere count.
TetMesh mesh_model(double h, const std::string& source, bool user_input) {
  return gmsh_call(source, user_input, "meshing the volume", [&] {
    set_mesh_options();
    gmsh::model::mesh::clear();
    gmsh::option::setNumber("Mesh.MeshSizeMin", h);
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::model::mesh::generate(3);
    refuse_other_volume_elements(source);
    return extract_tets(source);
  });
}

// The box as a grid of round(L_i / h) cells along each axis, each cell cut into six tetrahedra
// (Gmsh transfinite volume): "4 tetrahedra per side" as the paper's Figure 2 shows its reference
// mesh. Its packing scales with the cell count, where the unstructured mesh's coarse surface
// edges make the coarse meshes relatively finer (docs/performance.md "Packing").
// Cells of the structured grid along a side of length `length` (at least one).
long grid_cells(double length, double h) { return std::max(1L, std::lround(length / h)); }

TetMesh mesh_box_structured(const std::array<double, 3>& size, double h, const std::string& source) {
  return gmsh_call(source, false, "meshing the box's grid", [&] {
    set_mesh_options();
    gmsh::model::mesh::clear();
    gmsh::vectorpair curves;
    gmsh::model::getEntities(curves, 1);
    for (const auto& [dim, tag] : curves) {
      double lo[3], hi[3];
      gmsh::model::getBoundingBox(dim, tag, lo[0], lo[1], lo[2], hi[0], hi[1], hi[2]);
      int axis = 0;  // an edge of the box runs along one axis
      for (int i = 1; i < 3; ++i)
        if (hi[i] - lo[i] > hi[axis] - lo[axis]) axis = i;
      const long cells = grid_cells(size[axis], h);
      gmsh::model::mesh::setTransfiniteCurve(tag, static_cast<int>(cells + 1));
    }
    gmsh::vectorpair surfaces, volumes;
    gmsh::model::getEntities(surfaces, 2);
    for (const auto& [dim, tag] : surfaces) gmsh::model::mesh::setTransfiniteSurface(tag);
    gmsh::model::getEntities(volumes, 3);
    for (const auto& [dim, tag] : volumes) gmsh::model::mesh::setTransfiniteVolume(tag);
    gmsh::model::mesh::generate(3);
    refuse_other_volume_elements(source);
    return extract_tets(source);
  });
}

// The tets of the current model at size h and, with `with_surface`, its true surface.
MeshedGeometry mesh_volume_and_surface(double h, const std::string& source, bool user_input, bool with_surface) {
  MeshedGeometry g;
  g.mesh = mesh_model(h, source, user_input);
  check_tet_mesh(g.mesh, source);
  if (with_surface)
    g.true_surface = mesh_true_surface(h, kSurfaceDeviation * mean_edge_length(g.mesh), source, user_input);
  return g;
}

std::string box_source(const SpecimenConfig& s) {
  return fmt::format("specimen (box {} x {} x {} m)", s.size[0], s.size[1], s.size[2]);
}

// The box's faces are planes: its tet mesh's boundary is its surface (no true surface).
MeshedGeometry mesh_box(const SpecimenConfig& s) {
  for (double v : s.size) require_positive(v, "specimen.size", "length for each of x, y, z");
  const double h = target_element_size(s, std::min(s.size[1], s.size[2]));
  check_tet_count(s, s.size[0] * s.size[1] * s.size[2], h);
  const std::string source = box_source(s);
  GmshSession session;
  gmsh_call(source, false, "making the box", [&] {
    gmsh::model::add("box");
    gmsh::model::occ::addBox(0, 0, 0, s.size[0], s.size[1], s.size[2]);
    gmsh::model::occ::synchronize();
  });
  MeshedGeometry g;
  g.mesh = s.box_mesh == BoxMesh::structured ? mesh_box_structured(s.size, h, source) : mesh_model(h, source, false);
  if (s.box_mesh == BoxMesh::structured && s.mesh_jitter > 0) {
    std::array<long, 3> cells{};
    for (int k = 0; k < 3; ++k) cells[k] = grid_cells(s.size[k], h);
    jitter_grid_nodes(g.mesh, s.size, cells, s.mesh_jitter, s.seed);
  }
  check_tet_mesh(g.mesh, source);
  return g;
}

MeshedGeometry mesh_cylinder(const SpecimenConfig& s, bool with_surface) {
  require_positive(s.diameter, "specimen.diameter", "diameter");
  require_positive(s.height, "specimen.height", "height");
  const double h = target_element_size(s, s.diameter);
  check_tet_count(s, s.diameter * s.diameter * s.height, h);
  const std::string source = fmt::format("specimen (cylinder, diameter {} m, height {} m)", s.diameter, s.height);
  GmshSession session;
  gmsh_call(source, false, "making the cylinder", [&] {
    gmsh::model::add("cylinder");
    gmsh::model::occ::addCylinder(0, 0, 0, s.height, 0, 0, s.diameter / 2);
    gmsh::model::occ::synchronize();
  });
  return mesh_volume_and_surface(h, source, false, with_surface);
}

// A .geo or STEP file: read, measured, meshed.
MeshedGeometry mesh_geometry_file(const SpecimenConfig& s, const std::string& source, bool step, bool with_surface) {
  GmshSession session;
  double width = 0, volume = 0;
  gmsh_call(source, true, "reading the geometry", [&] {
    gmsh::option::setString("Geometry.OCCTargetUnit", "M");  // STEP files carry their unit
    if (step) {  // gmsh::open would take a .Step (mixed case) for a .geo script
      gmsh::model::add("step");
      gmsh::vectorpair shapes;
      gmsh::model::occ::importShapes(s.file, shapes, true, "step");
      gmsh::model::occ::synchronize();
    } else {
      gmsh::open(s.file);
    }
    gmsh::vectorpair volumes;
    gmsh::model::getEntities(volumes, 3);
    if (volumes.empty())
      throw InputError(fmt::format("{}: the geometry defines no volume: define a closed solid (in a .geo: "
                                   "Volume, or with SetFactory(\"OpenCASCADE\") Box, Cylinder, ...)",
                                   source));
    constexpr double inf = std::numeric_limits<double>::infinity();
    double lo[3] = {inf, inf, inf}, hi[3] = {-inf, -inf, -inf};
    for (const auto& [dim, tag] : volumes) {
      double b[6];
      gmsh::model::getBoundingBox(dim, tag, b[0], b[1], b[2], b[3], b[4], b[5]);
      for (int i = 0; i < 3; ++i) {
        lo[i] = std::min(lo[i], b[i]);
        hi[i] = std::max(hi[i], b[i + 3]);
      }
    }
    width = std::min({hi[0] - lo[0], hi[1] - lo[1], hi[2] - lo[2]});
    volume = (hi[0] - lo[0]) * (hi[1] - lo[1]) * (hi[2] - lo[2]);
    if (!positive_finite(width))
      throw InputError(fmt::format("{}: the geometry's bounding box has a zero or undefined extent ({})", source, width));
  });
  const double h = target_element_size(s, width);
  check_tet_count(s, volume, h);
  return mesh_volume_and_surface(h, source, true, with_surface);
}

// An existing .msh: read as it is. Without the CAD, its boundary is its surface.
MeshedGeometry read_mesh_file(const SpecimenConfig& s, const std::string& source) {
  GmshSession session;
  MeshedGeometry g;
  g.mesh = gmsh_call(source, true, "reading the mesh", [&] {
    gmsh::open(s.file);
    refuse_other_volume_elements(source);
    TetMesh m = extract_tets(source);
    if (m.tets.empty()) {
      std::vector<int> surface;
      gmsh::model::mesh::getElementTypes(surface, 2);
      throw InputError(fmt::format("{}: the file has no tetrahedra{}: give a volume mesh (gmsh -3 file.geo -o "
                                   "file.msh) or the geometry itself (.geo, .step)",
                                   source, surface.empty() ? "" : " (only a surface mesh)"));
    }
    return m;
  });
  check_particle_estimate(s, static_cast<double>(g.mesh.tets.size()), source);
  check_tet_mesh(g.mesh, source);
  return g;
}

MeshedGeometry mesh_file(const SpecimenConfig& s, bool with_surface) {
  if (s.file.empty()) throw InputError("specimen.file: shape 'mesh' needs a file (.geo, .step, .stp or .msh)");
  const std::string source = fmt::format("specimen.file '{}'", s.file);
  const std::string ext = lower(std::filesystem::path(s.file).extension().string());
  if (ext != ".geo" && ext != ".step" && ext != ".stp" && ext != ".msh")
    throw InputError(fmt::format("{}: unknown extension '{}': expected a Gmsh geometry (.geo), a STEP file "
                                 "(.step, .stp) or a Gmsh tetrahedral mesh (.msh)",
                                 source, std::filesystem::path(s.file).extension().string()));
  std::error_code ec;
  if (!std::filesystem::is_regular_file(s.file, ec) || !std::ifstream(s.file))
    throw InputError(fmt::format("{}: cannot read the file (no such file, or not readable)", source));
  return ext == ".msh" ? read_mesh_file(s, source) : mesh_geometry_file(s, source, ext != ".geo", with_surface);
}

MeshedGeometry mesh_geometry(const SpecimenConfig& s, bool with_surface) {
  if (s.shape == SpecimenShape::box) return mesh_box(s);
  if (s.shape == SpecimenShape::cylinder) return mesh_cylinder(s, with_surface);
  if (s.shape == SpecimenShape::mesh) return mesh_file(s, with_surface);
  if (s.shape == SpecimenShape::packing)
    throw InputError("specimen.shape: 'packing' reads its spheres from specimen.file and has no mesh");
  throw InputError(fmt::format("specimen.shape: unknown shape '{}': expected box, cylinder or mesh", s.shape));
}

}  // namespace

double target_element_size(const SpecimenConfig& s, double width) {
  if (s.element_size) {
    require_positive(*s.element_size, "specimen.element_size", "element size");
    return *s.element_size;
  }
  if (!positive_finite(s.tets_per_width))
    throw InputError(fmt::format("specimen.tets_per_width: expected a positive number, got {}", s.tets_per_width));
  return width / s.tets_per_width;
}

TetMesh mesh_specimen(const SpecimenConfig& s) { return mesh_geometry(s, false).mesh; }

MeshedGeometry mesh_specimen_geometry(const SpecimenConfig& s) { return mesh_geometry(s, true); }

void write_msh(const TetMesh& mesh, const std::string& path) {
  const std::string source = fmt::format("writing the mesh '{}'", path);
  std::error_code ec;
  std::filesystem::remove(path, ec);  // so that a file left from before cannot pass for the new one
  GmshSession session;
  gmsh_call(source, false, "writing the mesh", [&] {
    gmsh::model::add("cdem");
    const int volume = gmsh::model::addDiscreteEntity(3);
    std::vector<std::size_t> node_tags(mesh.nodes.size());
    std::vector<double> coord(3 * mesh.nodes.size());
    for (std::size_t i = 0; i < mesh.nodes.size(); ++i) {
      node_tags[i] = i + 1;
      for (int k = 0; k < 3; ++k) coord[3 * i + static_cast<std::size_t>(k)] = mesh.nodes[i][k];
    }
    gmsh::model::mesh::addNodes(3, volume, node_tags, coord);
    std::vector<std::size_t> element_tags(mesh.tets.size()), element_nodes(4 * mesh.tets.size());
    for (std::size_t t = 0; t < mesh.tets.size(); ++t) {
      element_tags[t] = t + 1;
      for (std::size_t j = 0; j < 4; ++j) element_nodes[4 * t + j] = std::size_t{mesh.tets[t][j]} + 1;
    }
    gmsh::model::mesh::addElementsByType(volume, 4, element_tags, element_nodes);
    gmsh::option::setNumber("Mesh.MshFileVersion", 4.1);
    gmsh::option::setNumber("Mesh.Binary", 1);
    gmsh::option::setNumber("Mesh.SaveAll", 1);
    gmsh::write(path);
  });
  if (!std::filesystem::is_regular_file(path, ec)) throw RunError(fmt::format("cannot write the mesh '{}'", path));
}

}  // namespace cdem
