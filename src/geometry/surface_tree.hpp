// The signed distance to a closed surface (geometry/surface_mesh.hpp), answered by a bounding-box
// tree of its triangles: a query visits the boxes nearer than the best triangle found so far,
// nearest first, so that it looks at a few triangles around the nearest point whatever the
// triangles' sizes (the fine triangles of a true surface next to the large ones of its flat
// faces) and however deep the point. The sign is that of the angle-weighted pseudo-normal at the
// nearest point (Baerentzen & Aanaes 2005): exact at the sharp edges and corners too.
#pragma once
#include <array>
#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "core/vec3.hpp"
#include "geometry/surface_mesh.hpp"

namespace cdem {

class SurfaceTree {
 public:
  SurfaceTree() = default;
  // `surface`: closed and oriented outward. Throws InputError naming `source` if it is not closed.
  SurfaceTree(const SurfaceMesh& surface, const std::string& source);

  struct Nearest {
    double distance;  // m, signed: negative inside (or on the surface), positive outside
    Vec3 point;       // the nearest point of the surface
    Vec3 normal;      // the pseudo-normal there (unit, outward)
    std::uint32_t triangle;  // of the surface (its index there); of equally near ones the first
  };
  // The nearest point of the surface if it lies within `reach` of p (distance <= reach).
  std::optional<Nearest> nearest(const Vec3& p, double reach) const;
  // Whether p is inside the surface (on it counts as inside).
  bool inside(const Vec3& p) const;

  Vec3 lo() const { return nodes_.empty() ? Vec3{} : nodes_.front().lo; }  // the surface's bounding box
  Vec3 hi() const { return nodes_.empty() ? Vec3{} : nodes_.front().hi; }

 private:
  struct Node {
    Vec3 lo, hi;
    std::uint32_t first, count;  // a leaf: triangles [first, first + count) of the tree's order
    std::uint32_t left = 0;      // an inner node (count 0): children left and left + 1
  };
  struct Item {
    Vec3 a, b, c, normal;
    PseudoNormals pseudo;
    std::uint32_t triangle;
  };
  void build(std::uint32_t slot, std::vector<std::uint32_t>& order, std::uint32_t first, std::uint32_t count,
             const std::vector<Vec3>& centroid);
  void bound(std::uint32_t slot);  // the boxes, from the leaves up

  std::vector<Node> nodes_;  // nodes_[0]: the root
  std::vector<Item> items_;  // the triangles, in the tree's order
};

}  // namespace cdem
