// The domain of the packing: the union of the mesh's tets and its boundary triangles or, when the
// geometry stage gives one, the solid inside the true surface (a fine triangulation of the CAD
// surfaces, geometry/cad_surface.hpp). Answers "is this point inside?", "how far is the
// boundary?", fits a sphere inside by the push-and-shrink rule of docs/model.md 3 step 10, and gives
// the virtual boundary spheres (radius 100 L, one outside every boundary face of the tet mesh,
// tangent to it at its centroid; with a true surface, to the plane parallel to the face through
// the true surface's point nearest that centroid: the push-and-shrink corrects what a plane misses
// of a curved surface).
#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "geometry/surface_mesh.hpp"
#include "geometry/surface_tree.hpp"
#include "packing/ball.hpp"
#include "packing/cell_grid.hpp"
#include "packing/face_index.hpp"
#include "packing/mesh_info.hpp"
#include "packing/side_cells.hpp"

namespace cdem::packing {

struct VirtualNeighbour {
  std::uint32_t face;
  Ball ball;      // the virtual sphere
  double gap;     // from the query point to its surface
};

class Domain {
 public:
  // `face_cell` sizes the index of boundary faces (about the largest query reach). A non-empty
  // `true_surface` (closed, outward) is the boundary of the domain instead of the tets. Queries
  // use internal scratch space: one Domain serves one thread.
  Domain(const TetMesh& mesh, const MeshInfo& info, double virtual_radius, double face_cell,
         const SurfaceMesh& true_surface = {});

  // In the union of the tets (on a face counts); with a true surface, inside it (on it counts).
  bool contains(const Vec3& p) const;

  struct Nearest {
    double distance;  // m (unsigned)
    Vec3 point;
    Vec3 normal;      // outward: the face's, or the true surface's pseudo-normal there
  };
  // The boundary point nearest to p among the faces within `reach` of p, if any.
  std::optional<Nearest> nearest_boundary(const Vec3& p, double reach) const;

  // Push-and-shrink (step 10): while the sphere crosses the boundary by d > tol, move it inward
  // by d/2 and shrink it by d/2, so that it touches the boundary. The new sphere lies inside the
  // old one, so this never creates an overlap with another sphere. Returns false (nothing done)
  // when the centre is outside the tets; against a true surface, when the centre is outside it by
  // a radius or more (closer, d counts from the centre's signed distance and the push brings the
  // centre in: a sphere centred on the surface, as those of the boundary nodes, is halved).
  bool fit_inside(Ball& b, double tol) const;

  // The virtual spheres of the faces within `reach` of p, one per boundary plane (coplanar faces
  // give the one nearest p), sorted by gap then face.
  void virtual_near(const Vec3& p, double reach, std::vector<VirtualNeighbour>& out) const;

  const std::vector<Triangle>& faces() const { return boundary_.faces(); }  // of the tet mesh
  double virtual_radius() const { return virtual_radius_; }

 private:
  bool contains_by_tets(const Vec3& p) const;
  bool inside_true_surface(const Vec3& p) const;
  bool fit_inside_true_surface(Ball& b, double tol) const;

  const TetMesh& mesh_;
  double virtual_radius_;
  double length_scale_;
  CellGrid tet_cells_;
  std::vector<std::uint32_t> tet_start_, tet_items_;   // CSR: cell -> tets whose bbox meets it
  FaceIndex boundary_;               // the tet mesh's boundary faces
  std::optional<SurfaceTree> true_;  // the true surface, when given
  SideCells true_sides_;             // and the side of the cells it does not cross
  std::vector<Vec3> anchor_;         // per tet boundary face: where its virtual sphere touches
  mutable std::vector<std::uint32_t> near_;
};

}  // namespace cdem::packing
