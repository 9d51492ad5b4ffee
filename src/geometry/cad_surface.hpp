// The true surface of a specimen: its CAD surfaces (OpenCASCADE, through Gmsh), triangulated
// finely enough that the triangles depart from them by at most a given deviation, so that the
// packing can fit its spheres against the curved surfaces themselves rather than against the
// chords of the coarse tet mesh (a hole's chords lie inside the hole: spheres fitted to them would
// cross the round surface by up to the chords' depth, about a mean radius at 4 tets per width).
//
// Sizes come from each surface's curvature: a flat triangle through three points of a surface of
// largest principal curvature k, with circumradius rho, departs from it by about k rho^2 / 2 (the
// sagitta of a circle, R - sqrt(R^2 - rho^2)); for an equilateral triangle of edge e, rho = e / sqrt 3,
// so e = sqrt(6 deviation / k) keeps every triangle within the deviation, whatever the curvature
// (a fixed number of elements per 2 pi, Gmsh's Mesh.MeshSizeFromCurvature, would not: its chord
// depth grows with the radius). Each curved surface and curve gets the size of its largest
// curvature (sampled on a grid of its parameters), a curve also the sizes of the surfaces it
// bounds, flat ones the tet size h; sizes never fall below h / 100 (below that radius, about 2 % of
// h, the chords are within the deviation anyway). Gmsh grades the flat faces from their edges.
#pragma once
#include <string>

#include "geometry/surface_mesh.hpp"

namespace cdem {

// Inside an open GmshSession whose current model holds the specimen's volume(s): clears the mesh
// and triangulates the boundary of the union of the volumes as above (one thread, fixed seed:
// deterministic), oriented outward. Returns an empty surface when every boundary surface is flat
// enough that size h keeps the deviation (the tet mesh's boundary is then the surface already).
// Throws InputError (a user file, `user_input`) or RunError when Gmsh fails, or when the
// triangulation is not a closed surface.
SurfaceMesh mesh_true_surface(double h, double deviation, const std::string& source, bool user_input);

}  // namespace cdem
