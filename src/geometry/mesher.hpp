// The geometry stage: the specimen's tetrahedral mesh, made by Gmsh (C++ API, OpenCASCADE kernel).
//
//   box       [0, Lx] x [0, Ly] x [0, Lz] with size = [Lx, Ly, Lz]; x is the loading axis.
//   cylinder  axis x from x = 0 to x = height, centred on y = z = 0, radius diameter / 2.
//   mesh      specimen.file, chosen by its extension (case-insensitive):
//               .geo          Gmsh geometry script, coordinates in metres, meshed here;
//               .step / .stp  CAD, converted to metres from the unit the file declares, meshed here
//                             (Gmsh itself labels the STEP files it writes millimetres: write them
//                             with Geometry.OCCTargetUnit = "M" so that they read back in metres);
//               .msh          an existing tetrahedral mesh, taken as it is (no re-meshing).
//
// Element size: h = smallest width / tets_per_width (box: min(Ly, Lz); cylinder: diameter; user
// geometry: the smallest extent of its bounding box), or element_size when given.
//   box, box_mesh structured (the default): round(L_i / h) cells along each axis (at least one),
//     each cut into six tetrahedra (Gmsh transfinite volume): the paper's "4 tetrahedra per side"
//     (its Fig. 2) is 4 cells across the 0.20 m width of its 0.45 x 0.20 x 0.20 m box, 9 x 4 x 4.
//   otherwise (box_mesh unstructured, cylinder, .geo, .step): Gmsh's Delaunay mesh with the uniform
//     element size h (Mesh.MeshSizeMin = Max, which overrides any sizes a .geo sets); its mean edge
//     runs 12-30 % longer than h. Curved boundaries are faceted at that size (a cylinder at 4 tets
//     per diameter has about 2 % less volume than the round one): mesh_specimen_geometry also
//     gives the true surface, a fine triangulation of the CAD surfaces that the packing fits its
//     spheres against (geometry/cad_surface.hpp).
// A size that would make over 2e7 tets is refused.
//
// Meshing is deterministic: one thread, fixed seeds, no configuration files read; the same
// input gives the same nodes and tets, bit for bit, on the same build.
//
// Gmsh is a process-wide singleton: each call holds a lock, initialises it, and finalises it
// before returning (also when it throws), restoring the calling thread's OpenMP thread count and
// the C locale, which gmsh::initialize changes. Calls from several threads run one at a time.
#pragma once
#include <string>

#include "geometry/surface_mesh.hpp"
#include "geometry/tet_mesh.hpp"
#include "geometry/specimen_config.hpp"

namespace cdem {

// The specimen's mesh: only the linear tetrahedra (Gmsh element type 4) of the volume(s), nodes
// renumbered densely from 0 in Gmsh's node-tag order keeping only nodes some tet uses, every tet
// positively oriented, and check_tet_mesh passed. Throws InputError (naming the specimen key and
// the fix) for a bad shape, size or file, a file Gmsh cannot read, one with no volume, a .msh
// without tetrahedra or with other volume elements, or a mesh that is not a closed valid volume.
TetMesh mesh_specimen(const SpecimenConfig& specimen);

struct MeshedGeometry {
  TetMesh mesh;  // as mesh_specimen gives it
  // The CAD surfaces of a cylinder, .geo or STEP, triangulated within about 1.2e-3 of the tet
  // mesh's mean edge L (1 % of the packing's mean radius L / 8; geometry/cad_surface.hpp), oriented
  // outward; empty when the tet mesh's own boundary is the surface: a box, a geometry whose faces
  // are all flat, a .msh (no CAD).
  SurfaceMesh true_surface;
};

// The mesh and the true surface, from one Gmsh session (the same mesh as mesh_specimen's).
MeshedGeometry mesh_specimen_geometry(const SpecimenConfig& specimen);

// The element size h (m) mesh_specimen aims at for a geometry whose smallest width is `width`.
double target_element_size(const SpecimenConfig& specimen, double width);

// Refuses a mesh of `tets` tetrahedra whose packing would exceed specimen.max_particles, before the
// packing starts (a mesh estimate: about 10 DEs per tet); `what` names the key or file in the message.
void check_particle_estimate(const SpecimenConfig& specimen, double tets, const std::string& what);

// Writes the mesh as a Gmsh MSH 4.1 binary file (nodes tagged 1..n in order, tets 1..m in order),
// which mesh_specimen reads back to the identical TetMesh. Throws RunError if it cannot write.
void write_msh(const TetMesh& mesh, const std::string& path);

}  // namespace cdem
