#include "geometry/gmsh_session.hpp"

#include <algorithm>
#include <clocale>
#include <limits>
#include <utility>

#include <gmsh.h>
#include <omp.h>

namespace cdem {
namespace {

std::string current_locale() {
  const char* l = std::setlocale(LC_ALL, nullptr);
  return l != nullptr ? l : "C";
}

}  // namespace

GmshSession::GmshSession()
    : lock_(mutex()), omp_threads_(omp_get_max_threads()), omp_dynamic_(omp_get_dynamic()), locale_(current_locale()) {
  try {
    gmsh::initialize(0, nullptr, /*readConfigFiles=*/false);
    initialized_ = true;
    gmsh::option::setNumber("General.Terminal", 0);
  } catch (...) {
    close();
    throw;
  }
}

std::mutex& GmshSession::mutex() {
  static std::mutex m;
  return m;
}

void GmshSession::close() noexcept {
  if (initialized_) {
    initialized_ = false;
    try {
      gmsh::finalize();
    } catch (...) {  // nothing sensible to do: the session is over either way
    }
  }
  omp_set_num_threads(omp_threads_);
  omp_set_dynamic(omp_dynamic_);
  std::setlocale(LC_ALL, locale_.c_str());
}

void set_mesh_options() {
  gmsh::option::setNumber("General.NumThreads", 1);
  gmsh::option::setNumber("Mesh.RandomSeed", 1);
  gmsh::option::setNumber("Mesh.Algorithm", 6);    // 2D: Frontal-Delaunay
  // 3D: Delaunay. HXT (10) is 2-3 times faster but, in Gmsh 4.8, not reproducible even on one thread.
  gmsh::option::setNumber("Mesh.Algorithm3D", 1);
  gmsh::option::setNumber("Mesh.Optimize", 1);
  gmsh::option::setNumber("Mesh.OptimizeNetgen", 0);
  gmsh::option::setNumber("Mesh.ElementOrder", 1);
  gmsh::option::setNumber("Mesh.RecombineAll", 0);
  gmsh::option::setNumber("Mesh.Recombine3DAll", 0);
  gmsh::option::setNumber("Mesh.SubdivisionAlgorithm", 0);
  gmsh::option::setNumber("Mesh.MeshSizeFactor", 1);
  gmsh::option::setNumber("Mesh.MeshSizeFromCurvature", 0);
}

std::vector<Vec3> renumber_nodes(std::vector<std::size_t>& element_nodes, const std::string& source) {
  std::vector<std::size_t> node_tags;
  std::vector<double> coord, parametric;
  gmsh::model::mesh::getNodes(node_tags, coord, parametric, -1, -1, false, false);

  std::vector<std::size_t> used = element_nodes;
  std::sort(used.begin(), used.end());
  used.erase(std::unique(used.begin(), used.end()), used.end());
  if (used.size() > std::numeric_limits<std::uint32_t>::max())
    throw InputError(fmt::format("{}: the mesh has {} nodes, more than 2^32 - 1", source, used.size()));

  std::vector<std::pair<std::size_t, std::size_t>> position(node_tags.size());  // tag, index in coord
  for (std::size_t i = 0; i < node_tags.size(); ++i) position[i] = {node_tags[i], i};
  std::sort(position.begin(), position.end());

  std::vector<Vec3> nodes(used.size());
  for (std::size_t i = 0; i < used.size(); ++i) {
    const auto it = std::lower_bound(position.begin(), position.end(), std::pair<std::size_t, std::size_t>{used[i], 0});
    if (it == position.end() || it->first != used[i])
      throw InputError(
          fmt::format("{}: an element refers to node {}, which the file does not define", source, used[i]));
    const std::size_t k = 3 * it->second;
    nodes[i] = {coord[k], coord[k + 1], coord[k + 2]};
  }
  for (std::size_t& tag : element_nodes)
    tag = static_cast<std::size_t>(std::lower_bound(used.begin(), used.end(), tag) - used.begin());
  return nodes;
}

}  // namespace cdem
