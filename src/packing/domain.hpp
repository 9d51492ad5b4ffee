// The domain of the packing: the union of the mesh's tets and its boundary triangles.
// Answers "is this point inside?", "how far is the boundary?", fits a sphere inside by the
// push-and-shrink rule of MODEL.md 3 step 10, and gives the virtual boundary spheres
// (radius 100 L, one outside every boundary face, tangent to it at its centroid).
#pragma once
#include <cstdint>
#include <optional>
#include <utility>
#include <vector>

#include "packing/ball.hpp"
#include "packing/cell_grid.hpp"
#include "packing/face_index.hpp"
#include "packing/mesh_info.hpp"

namespace cdem::packing {

struct VirtualNeighbour {
  std::uint32_t face;
  Ball ball;      // the virtual sphere
  double gap;     // from the query point to its surface
};

class Domain {
 public:
  // `face_cell` sizes the index of boundary faces (about the largest query reach). Queries use
  // internal scratch space: one Domain serves one thread.
  Domain(const TetMesh& mesh, const MeshInfo& info, double virtual_radius, double face_cell);

  bool contains(const Vec3& p) const;

  using Nearest = FaceIndex::Nearest;
  // The boundary point nearest to p among the faces within `reach` of p, if any.
  std::optional<Nearest> nearest_boundary(const Vec3& p, double reach) const;

  // Push-and-shrink (step 10): while the sphere crosses the boundary by d > tol, move it inward
  // by d/2 and shrink it by d/2, so that it touches the boundary. The new sphere lies inside the
  // old one, so this never creates an overlap with another sphere. Returns false when the centre
  // is outside the domain (nothing done).
  bool fit_inside(Ball& b, double tol) const;

  // The virtual spheres of the faces within `reach` of p, one per boundary plane (coplanar faces
  // give the one nearest p), sorted by gap then face.
  void virtual_near(const Vec3& p, double reach, std::vector<VirtualNeighbour>& out) const;

  const std::vector<Triangle>& faces() const { return boundary_.faces(); }
  double virtual_radius() const { return virtual_radius_; }

 private:
  bool contains_by_tets(const Vec3& p) const;

  const TetMesh& mesh_;
  double virtual_radius_;
  double length_scale_;
  CellGrid tet_cells_;
  std::vector<std::uint32_t> tet_start_, tet_items_;   // CSR: cell -> tets whose bbox meets it
  FaceIndex boundary_;  // the boundary faces
  mutable std::vector<std::uint32_t> near_;
};

}  // namespace cdem::packing
