#include "assembly/fabric.hpp"

#include <Eigen/Dense>

namespace cdem {

std::array<double, 3> fabric_eigenvalues(const Assembly& a) {
  Eigen::Matrix3d f = Eigen::Matrix3d::Zero();
  for (const auto& l : a.links) {
    const Vec3 d = a.spheres.centre[l[1]] - a.spheres.centre[l[0]];
    const Eigen::Vector3d n = Eigen::Vector3d(d.x, d.y, d.z).normalized();
    f += n * n.transpose();
  }
  if (!a.links.empty()) f /= static_cast<double>(a.links.size());
  const Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> solver(f, Eigen::EigenvaluesOnly);
  const Eigen::Vector3d e = solver.eigenvalues();  // ascending
  return {e[0], e[1], e[2]};
}

}  // namespace cdem
