#include "geometry/cad_surface.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <functional>
#include <map>
#include <utility>
#include <vector>

#include <gmsh.h>

#include "geometry/gmsh_session.hpp"

namespace cdem {
namespace {

constexpr int kSamples = 9;          // curvature samples along each parameter of a curve or surface
constexpr double kSmallest = 1e-2;   // no element smaller than this fraction of h

// The largest |curvature| of the entity on a grid of its parameters (1 / m). Non-finite values,
// at degenerate points such as a cone's apex, are skipped. On a surface, the principal curvatures
// too: Gmsh 4.8 gives no (maximum) curvature for the surfaces of its built-in kernel (0), but
// principal curvatures from their parametrization.
double largest_curvature(int dim, int tag) {
  std::vector<double> lo, hi, parameters, curvature, k_max, k_min, d_max, d_min;
  gmsh::model::getParametrizationBounds(dim, tag, lo, hi);
  const auto at = [&](int axis, int i) { return lo[axis] + (hi[axis] - lo[axis]) * i / (kSamples - 1); };
  for (int i = 0; i < kSamples; ++i) {
    if (dim == 1) {
      parameters.push_back(at(0, i));
      continue;
    }
    for (int j = 0; j < kSamples; ++j) {
      parameters.push_back(at(0, i));
      parameters.push_back(at(1, j));
    }
  }
  gmsh::model::getCurvature(dim, tag, parameters, curvature);
  if (dim == 2) {
    gmsh::model::getPrincipalCurvatures(tag, parameters, k_max, k_min, d_max, d_min);
    curvature.insert(curvature.end(), k_max.begin(), k_max.end());
    curvature.insert(curvature.end(), k_min.begin(), k_min.end());
  }
  double largest = 0;
  for (double k : curvature)
    if (std::isfinite(k)) largest = std::max(largest, std::abs(k));
  return largest;
}

// The element size that keeps a triangle within `deviation` of a surface of curvature k
// (cad_surface.hpp: e = sqrt(6 deviation / k)), within [kSmallest h, h].
double size_for(double k, double h, double deviation) {
  if (!(k > 0)) return h;
  return std::clamp(std::sqrt(6 * deviation / k), kSmallest * h, h);
}

// Removes the size callback however the meshing ends (it refers to this call's sizes).
struct SizeCallback {
  explicit SizeCallback(std::function<double(int, int, double, double, double)> f) {
    gmsh::model::mesh::setSizeCallback(std::move(f));
  }
  ~SizeCallback() {
    try {
      gmsh::model::mesh::removeSizeCallback();
    } catch (...) {  // the session is being torn down: nothing refers to the sizes any more
    }
  }
  SizeCallback(const SizeCallback&) = delete;
  SizeCallback& operator=(const SizeCallback&) = delete;
};

}  // namespace

SurfaceMesh mesh_true_surface(double h, double deviation, const std::string& source, bool user_input) {
  return gmsh_call(source, user_input, "triangulating the true surface", [&] {
    gmsh::vectorpair volumes, boundary;
    gmsh::model::getEntities(volumes, 3);
    // The boundary of the union: a face two volumes share is inside the specimen.
    gmsh::model::getBoundary(volumes, boundary, /*combined=*/true, /*oriented=*/false, /*recursive=*/false);
    std::map<std::pair<int, int>, double> size;  // (dim, tag) -> element size, m
    double smallest = h;
    for (auto& [dim, tag] : boundary) {
      tag = std::abs(tag);
      const double e = size_for(largest_curvature(2, tag), h, deviation);
      size[{2, tag}] = e;
      smallest = std::min(smallest, e);
    }
    gmsh::vectorpair curves;
    gmsh::model::getEntities(curves, 1);
    for (const auto& [dim, tag] : curves) {
      double e = size_for(largest_curvature(1, tag), h, deviation);
      std::vector<int> up, down;
      gmsh::model::getAdjacencies(1, tag, up, down);
      for (int surface : up)
        if (const auto it = size.find({2, surface}); it != size.end()) e = std::min(e, it->second);
      size[{1, tag}] = e;
      smallest = std::min(smallest, e);
    }
    if (smallest >= h) return SurfaceMesh{};  // all flat at this size: the tets' boundary is the surface

    set_mesh_options();
    // Delaunay without smoothing: only the triangles' nodes on the CAD and their size matter here,
    // not their shape; 3 times faster than Frontal-Delaunay with smoothing, for 15 % more triangles.
    gmsh::option::setNumber("Mesh.Algorithm", 5);
    gmsh::option::setNumber("Mesh.Smoothing", 0);
    gmsh::model::mesh::clear();
    gmsh::option::setNumber("Mesh.MeshSizeMin", smallest);  // no size a .geo sets goes finer
    gmsh::option::setNumber("Mesh.MeshSizeMax", h);
    gmsh::option::setNumber("Mesh.MeshSizeFromPoints", 0);
    gmsh::option::setNumber("Mesh.MeshSizeExtendFromBoundary", 1);  // flat faces graded from their edges
    {
      SizeCallback callback([&size, h](int dim, int tag, double, double, double) {
        const auto it = size.find({dim, tag});
        return it != size.end() ? it->second : h;
      });
      gmsh::model::mesh::generate(2);
    }
    std::vector<std::size_t> element_nodes;
    for (const auto& [dim, tag] : boundary) {
      std::vector<std::size_t> tags, nodes;
      gmsh::model::mesh::getElementsByType(2, tags, nodes, tag);  // 3-node triangles
      element_nodes.insert(element_nodes.end(), nodes.begin(), nodes.end());
    }
    SurfaceMesh s;
    s.nodes = renumber_nodes(element_nodes, source);
    s.triangles.resize(element_nodes.size() / 3);
    for (std::size_t t = 0; t < s.triangles.size(); ++t)
      for (std::size_t k = 0; k < 3; ++k) s.triangles[t][k] = static_cast<std::uint32_t>(element_nodes[3 * t + k]);
    orient_outward(s, source + " (its true surface)");
    return s;
  });
}

}  // namespace cdem
