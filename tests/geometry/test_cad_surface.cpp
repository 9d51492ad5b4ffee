// The true surface (geometry/cad_surface.hpp): a closed, outward triangulation of the CAD
// surfaces, within the deviation it promises of the analytic cylinder and hole, deterministic;
// none where the tet mesh's boundary is the surface already (flat faces, a .msh).
#include <algorithm>
#include <cmath>
#include <numbers>
#include <string>

#include <gtest/gtest.h>

#include "geometry/mesh_topology.hpp"
#include "geometry/mesher.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

SpecimenConfig cylinder(double d, double height, double tets_per_width) {
  SpecimenConfig s;
  s.shape = SpecimenShape::cylinder;
  s.diameter = d;
  s.height = height;
  s.tets_per_width = tets_per_width;
  return s;
}

SpecimenConfig from_file(const std::string& path, double tets_per_width = 4) {
  SpecimenConfig s;
  s.shape = SpecimenShape::mesh;
  s.file = path;
  s.tets_per_width = tets_per_width;
  return s;
}

SpecimenConfig holed_plate() { return from_file(std::string(CDEM_SOURCE_DIR) + "/examples/specimen_holed_plate.geo"); }

// The largest distance from the triangles (their vertices, edge midpoints and centroid) to the
// surface whose unsigned distance function is `depth`.
template <class Depth>
double largest_deviation(const SurfaceMesh& s, Depth depth) {
  double worst = 0;
  for (const auto& t : s.triangles) {
    const Vec3 &a = s.nodes[t[0]], &b = s.nodes[t[1]], &c = s.nodes[t[2]];
    for (const Vec3& p : {a, b, c, (a + b) * 0.5, (b + c) * 0.5, (a + c) * 0.5, (a + b + c) / 3.0})
      worst = std::max(worst, depth(p));
  }
  return worst;
}

// 1 % of the packing's mean radius L / 8 (1.2e-3 L measured on both).
constexpr double kDeviation = 1.25e-3;

TEST(CadSurface, CylinderWithinItsDeviation) {
  const SpecimenConfig spec = cylinder(0.16, 0.32, 4);
  const MeshedGeometry g = mesh_specimen_geometry(spec);
  const TetMesh tets = mesh_specimen(spec);
  EXPECT_EQ(g.mesh.nodes, tets.nodes);  // the same tets as without the surface
  EXPECT_EQ(g.mesh.tets, tets.tets);
  const double L = mean_edge_length(g.mesh), R = 0.08, H = 0.32;
  const SurfaceMesh& s = g.true_surface;
  ASSERT_GT(s.triangles.size(), 1000u);
  const auto depth = [&](const Vec3& p) {
    return std::min(std::abs(R - std::hypot(p.y, p.z)), std::min(std::abs(p.x), std::abs(H - p.x)));
  };
  EXPECT_LE(largest_deviation(s, depth), kDeviation * L);
  const double exact = std::numbers::pi * R * R * H;
  EXPECT_LT(enclosed_volume(s), exact);  // inscribed, outward
  EXPECT_GT(enclosed_volume(s), (1 - 1e-3) * exact);
  EXPECT_LT(total_volume(g.mesh), 0.98 * exact);  // the tets' chords: 2 % short at 4 tets per diameter
}

TEST(CadSurface, HoledPlateWithinItsDeviation) {
  const MeshedGeometry g = mesh_specimen_geometry(holed_plate());
  const double L = mean_edge_length(g.mesh);
  const SurfaceMesh& s = g.true_surface;
  ASSERT_GT(s.triangles.size(), 1000u);
  const auto depth = [&](const Vec3& p) {
    double d = std::abs(std::hypot(p.x - 0.20, p.y - 0.10) - 0.03);
    const Vec3 size{0.40, 0.20, 0.10};
    for (int k = 0; k < 3; ++k) d = std::min({d, std::abs(p[k]), std::abs(size[k] - p[k])});
    return d;
  };
  EXPECT_LE(largest_deviation(s, depth), kDeviation * L);
  const double exact = 0.40 * 0.20 * 0.10 - std::numbers::pi * 0.03 * 0.03 * 0.10;
  EXPECT_NEAR(enclosed_volume(s), exact, 1e-4 * exact);
  EXPECT_GT(total_volume(g.mesh), exact);  // the hole's chords lie inside the hole
}

// Gmsh's built-in kernel (no OpenCASCADE): its curved surfaces have no maximum curvature in
// Gmsh 4.8, only principal ones, which must be enough to size them.
TEST(CadSurface, BuiltInKernelCylinder) {
  test::TempDir dir;
  const std::string geo = dir.write("c.geo",
                                    "Point(1) = {0, 0, 0}; Point(2) = {0.03, 0, 0}; Point(3) = {0, 0.03, 0};\n"
                                    "Point(4) = {-0.03, 0, 0}; Point(5) = {0, -0.03, 0};\n"
                                    "Circle(1) = {2, 1, 3}; Circle(2) = {3, 1, 4}; Circle(3) = {4, 1, 5};\n"
                                    "Circle(4) = {5, 1, 2}; Curve Loop(1) = {1, 2, 3, 4}; Plane Surface(1) = {1};\n"
                                    "Extrude {0, 0, 0.1} { Surface{1}; }\n");
  const MeshedGeometry g = mesh_specimen_geometry(from_file(geo));
  const double L = mean_edge_length(g.mesh), R = 0.03, H = 0.1;
  ASSERT_FALSE(g.true_surface.empty());
  const auto depth = [&](const Vec3& p) {
    return std::min(std::abs(R - std::hypot(p.x, p.y)), std::min(std::abs(p.z), std::abs(H - p.z)));
  };
  EXPECT_LE(largest_deviation(g.true_surface, depth), kDeviation * L);
  EXPECT_NEAR(enclosed_volume(g.true_surface), std::numbers::pi * R * R * H, 1e-3 * std::numbers::pi * R * R * H);
}

TEST(CadSurface, Deterministic) {
  const SpecimenConfig spec = cylinder(0.06, 0.12, 3);
  const MeshedGeometry a = mesh_specimen_geometry(spec), b = mesh_specimen_geometry(spec);
  ASSERT_FALSE(a.true_surface.empty());
  EXPECT_EQ(a.true_surface.nodes, b.true_surface.nodes);
  EXPECT_EQ(a.true_surface.triangles, b.true_surface.triangles);
}

TEST(CadSurface, NoneWhereTheTetsBoundaryIsTheSurface) {
  SpecimenConfig box;
  box.shape = SpecimenShape::box;
  box.size = {0.2, 0.1, 0.1};
  EXPECT_TRUE(mesh_specimen_geometry(box).true_surface.empty());
  test::TempDir dir;
  const std::string geo = dir.write("b.geo", "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 0.2, 0.1, 0.1};\n");
  EXPECT_TRUE(mesh_specimen_geometry(from_file(geo)).true_surface.empty());  // flat faces only
  const std::string msh = (dir.path() / "c.msh").string();
  write_msh(mesh_specimen(cylinder(0.06, 0.12, 3)), msh);
  EXPECT_TRUE(mesh_specimen_geometry(from_file(msh)).true_surface.empty());  // no CAD
}

}  // namespace
}  // namespace cdem
