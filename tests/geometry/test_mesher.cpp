// mesh_specimen: Gmsh meshes of the box, the cylinder and user files (.geo, .step, .msh), their
// volumes, element sizes and validity, determinism, and the refusals. Coarse meshes: each test
// takes well under a second.
#include <clocale>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <numbers>
#include <string>

#include <gmsh.h>
#include <gtest/gtest.h>
#include <omp.h>
#include <unistd.h>

#include "geometry/mesh_topology.hpp"
#include "geometry/mesher.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::input_error;
using test::TempDir;

SpecimenConfig box(double lx = 0.45, double ly = 0.20, double lz = 0.20) {
  SpecimenConfig s;
  s.shape = SpecimenShape::box;
  s.size = {lx, ly, lz};
  return s;
}

SpecimenConfig file(const std::string& path) {
  SpecimenConfig s;
  s.shape = SpecimenShape::mesh;
  s.file = path;
  return s;
}

void expect_valid(const TetMesh& m) {
  ASSERT_FALSE(m.tets.empty());
  for (std::size_t t = 0; t < m.tets.size(); ++t) ASSERT_GT(tet_volume(m, t), 0) << "tet " << t;
  EXPECT_NO_THROW(check_tet_mesh(m, "test"));
  // Every node is used (the mesher keeps only those).
  std::vector<bool> used(m.nodes.size(), false);
  for (const auto& t : m.tets)
    for (std::uint32_t n : t) used[n] = true;
  EXPECT_EQ(std::count(used.begin(), used.end(), false), 0);
}

double boundary_area(const TetMesh& m) {
  double a = 0;
  for (const auto& f : boundary_faces(m))
    a += 0.5 * norm(cross(m.nodes[f.nodes[1]] - m.nodes[f.nodes[0]], m.nodes[f.nodes[2]] - m.nodes[f.nodes[0]]));
  return a;
}

std::string holed_plate() { return std::string(CDEM_SOURCE_DIR) + "/examples/specimen_holed_plate.geo"; }

// Gmsh's mean edge runs 12-30 % longer than the uniform element size h it is given.
void expect_mean_edge_follows_size(double mean, double h) {
  EXPECT_GE(mean, 1.0 * h);
  EXPECT_LE(mean, 1.4 * h);
}

// The paper's reference: 4 tets across the 0.20 m width of a 0.45 x 0.20 x 0.20 m box, h = 0.05 m.
TEST(Mesher, ReferenceBox) {
  const TetMesh m = mesh_specimen(box());
  expect_valid(m);
  EXPECT_NEAR(total_volume(m), 0.45 * 0.2 * 0.2, 1e-9 * 0.018);
  EXPECT_NEAR(boundary_area(m), 2 * (0.45 * 0.2 + 0.2 * 0.2 + 0.45 * 0.2), 1e-12);
  const BoundingBox b = bounding_box(m);
  EXPECT_NEAR(norm(b.min), 0, 1e-12);
  EXPECT_NEAR(norm(b.max - Vec3(0.45, 0.2, 0.2)), 0, 1e-12);
  const double mean = mean_edge_length(m);
  expect_mean_edge_follows_size(mean, 0.05);
  RecordProperty("nodes", static_cast<int>(m.nodes.size()));
  RecordProperty("tets", static_cast<int>(m.tets.size()));
}

// The exact structured box (mesh_jitter 0): round(L_i / h) cells along each axis, six tets a cell,
// every node on the grid. The paper's reference: 9 x 4 x 4 cells of 0.05 m.
SpecimenConfig exact_grid() {
  SpecimenConfig s = box();
  s.mesh_jitter = 0;
  return s;
}

TEST(Mesher, StructuredBoxIsAGridOfSixTetCells) {
  const TetMesh m = mesh_specimen(exact_grid());
  expect_valid(m);
  EXPECT_EQ(m.tets.size(), 6u * 9 * 4 * 4);
  EXPECT_EQ(m.nodes.size(), 10u * 5 * 5);
  for (const Vec3& p : m.nodes)
    for (int i = 0; i < 3; ++i) ASSERT_NEAR(p[i] / 0.05, std::round(p[i] / 0.05), 1e-9) << p[i];
  for (std::size_t t = 0; t < m.tets.size(); ++t)
    ASSERT_NEAR(tet_volume(m, t), 0.05 * 0.05 * 0.05 / 6, 1e-12 * 0.018) << "tet " << t;
  SpecimenConfig s = exact_grid();
  s.tets_per_width = 7;  // h = 0.2 / 7: 0.45 / h = 15.75 -> 16 cells along x
  EXPECT_EQ(mesh_specimen(s).tets.size(), 6u * 16 * 7 * 7);
}

// specimen.mesh_jitter: the seed moves the grid's nodes (a face node within its face), the tets stay
// valid and fill the same box; the same seed gives the same mesh, another seed another one.
TEST(Mesher, JitteredGridKeepsTheBoxAndFollowsTheSeed) {
  const TetMesh grid = mesh_specimen(exact_grid());
  SpecimenConfig s = box();
  EXPECT_EQ(s.mesh_jitter, 0.15);  // the default: a disordered packing, one per seed
  const TetMesh a = mesh_specimen(s), again = mesh_specimen(s);
  s.seed = 2;
  const TetMesh b = mesh_specimen(s);
  for (const TetMesh* m : {&a, &b}) {
    expect_valid(*m);
    EXPECT_NEAR(total_volume(*m), 0.018, 1e-9 * 0.018);
  }
  ASSERT_EQ(a.nodes.size(), grid.nodes.size());
  const double size[3] = {0.45, 0.20, 0.20};
  std::size_t moved = 0;
  for (std::size_t i = 0; i < grid.nodes.size(); ++i) {
    EXPECT_EQ(a.nodes[i], again.nodes[i]);
    for (int k = 0; k < 3; ++k) {
      const double g = grid.nodes[i][k], d = a.nodes[i][k] - g;
      if (g < 1e-12 || g > size[k] - 1e-12) {
        EXPECT_EQ(d, 0.0) << "a node on a face left it";
      } else {
        EXPECT_LE(std::abs(d), 0.15 * 0.05 + 1e-12);
        moved += d != 0;
      }
    }
  }
  EXPECT_GT(moved, grid.nodes.size() / 2);
  std::size_t differ = 0;
  for (std::size_t i = 0; i < a.nodes.size(); ++i) differ += !(a.nodes[i] == b.nodes[i]);
  EXPECT_GT(differ, a.nodes.size() / 2);
}

TEST(Mesher, UnstructuredBoxOnRequest) {
  SpecimenConfig s = box();
  s.box_mesh = BoxMesh::unstructured;
  const TetMesh m = mesh_specimen(s);
  expect_valid(m);
  EXPECT_NEAR(total_volume(m), 0.018, 1e-9 * 0.018);
  EXPECT_NE(m.tets.size(), 6u * 9 * 4 * 4);
  std::size_t off_grid = 0;
  for (const Vec3& p : m.nodes)
    for (int i = 0; i < 3; ++i) off_grid += std::abs(p[i] / 0.05 - std::round(p[i] / 0.05)) > 1e-6;
  EXPECT_GT(off_grid, m.nodes.size() / 4);
}

TEST(Mesher, ElementSizeGivesAFinerMesh) {
  SpecimenConfig s = box();
  s.element_size = 0.03;
  const TetMesh fine = mesh_specimen(s);
  expect_valid(fine);
  EXPECT_NEAR(total_volume(fine), 0.018, 1e-9 * 0.018);
  expect_mean_edge_follows_size(mean_edge_length(fine), 0.03);
  EXPECT_GT(fine.tets.size(), mesh_specimen(box()).tets.size());
  EXPECT_DOUBLE_EQ(target_element_size(s, 0.2), 0.03);
  s.element_size.reset();
  s.tets_per_width = 7;
  EXPECT_DOUBLE_EQ(target_element_size(s, 0.2), 0.2 / 7);
}

TEST(Mesher, BoxWidthIsTheSmallerOfYAndZ) {
  SpecimenConfig s = box(0.3, 0.2, 0.1);
  const TetMesh m = mesh_specimen(s);
  expect_valid(m);
  EXPECT_NEAR(total_volume(m), 0.006, 1e-9 * 0.006);
  expect_mean_edge_follows_size(mean_edge_length(m), 0.1 / 4);
}

TEST(Mesher, Cylinder) {
  SpecimenConfig s;
  s.shape = SpecimenShape::cylinder;
  s.diameter = 0.16;
  s.height = 0.32;
  const TetMesh m = mesh_specimen(s);
  expect_valid(m);
  const double exact = std::numbers::pi * 0.16 * 0.16 / 4 * 0.32;
  EXPECT_NEAR(total_volume(m), exact, 0.03 * exact);
  EXPECT_LT(total_volume(m), exact);  // the facets are inside the round surface
  for (const Vec3& p : m.nodes) {
    ASSERT_LE(std::hypot(p.y, p.z), 0.08 + 1e-9);
    ASSERT_GE(p.x, -1e-12);
    ASSERT_LE(p.x, 0.32 + 1e-12);
  }
  expect_mean_edge_follows_size(mean_edge_length(m), 0.16 / 4);
}

TEST(Mesher, HoledPlateGeo) {
  const TetMesh m = mesh_specimen(file(holed_plate()));
  expect_valid(m);
  const double exact = 0.40 * 0.20 * 0.10 - std::numbers::pi * 0.03 * 0.03 * 0.10;
  EXPECT_NEAR(total_volume(m), exact, 0.03 * exact);
  for (const Vec3& p : m.nodes) ASSERT_GE(std::hypot(p.x - 0.20, p.y - 0.10), 0.03 - 1e-9);
  const BoundingBox b = bounding_box(m);
  EXPECT_NEAR(norm(b.min), 0, 1e-12);
  EXPECT_NEAR(norm(b.max - Vec3(0.40, 0.20, 0.10)), 0, 1e-12);
  expect_mean_edge_follows_size(mean_edge_length(m), 0.10 / 4);  // smallest extent: 0.10 m
}

TEST(Mesher, GeoOptionsAreOverridden) {
  TempDir dir;
  const std::string geo = dir.write("b.geo",
                                    "SetFactory(\"OpenCASCADE\");\nBox(1) = {0, 0, 0, 0.2, 0.1, 0.1};\n"
                                    "Mesh.ElementOrder = 2;\nMesh.MeshSizeMax = 0.001;\nMesh.RecombineAll = 1;\n");
  const TetMesh m = mesh_specimen(file(geo));
  expect_valid(m);
  EXPECT_NEAR(total_volume(m), 0.002, 1e-9 * 0.002);
  expect_mean_edge_follows_size(mean_edge_length(m), 0.025);
}

// Sends stdout to /dev/null while it lives (OpenCASCADE's STEP writer prints there).
class SilenceStdout {
 public:
  SilenceStdout() : saved_(dup(1)) {
    std::fflush(stdout);
    if (null_ != nullptr) dup2(fileno(null_), 1);
  }
  ~SilenceStdout() {
    std::fflush(stdout);
    dup2(saved_, 1);
    close(saved_);
    if (null_ != nullptr) std::fclose(null_);
  }
  SilenceStdout(const SilenceStdout&) = delete;
  SilenceStdout& operator=(const SilenceStdout&) = delete;

 private:
  int saved_;
  std::FILE* null_ = std::fopen("/dev/null", "w");
};

// A STEP written by Gmsh from a model in metres (the file says millimetres and holds 1000 times
// the numbers): read back in metres. The extension's case does not matter.
TEST(Mesher, StepFile) {
  TempDir dir;
  const std::string written = (dir.path() / "part.step").string(), step = (dir.path() / "part.Stp").string();
  {
    gmsh::initialize(0, nullptr, false);
    gmsh::option::setNumber("General.Terminal", 0);
    gmsh::option::setString("Geometry.OCCTargetUnit", "M");
    gmsh::model::add("part");
    gmsh::model::occ::addBox(0, 0, 0, 0.3, 0.1, 0.1);
    gmsh::model::occ::synchronize();
    {
      SilenceStdout quiet;
      gmsh::write(written);
    }
    gmsh::finalize();
  }
  std::filesystem::rename(written, step);
  const TetMesh m = mesh_specimen(file(step));
  expect_valid(m);
  EXPECT_NEAR(total_volume(m), 0.003, 1e-6 * 0.003);
  expect_mean_edge_follows_size(mean_edge_length(m), 0.025);
}

TEST(Mesher, MshRoundTrip) {
  TempDir dir;
  const TetMesh m = mesh_specimen(box(0.3, 0.2, 0.2));
  const std::string msh = (dir.path() / "box.msh").string();
  write_msh(m, msh);
  const TetMesh r = mesh_specimen(file(msh));
  EXPECT_EQ(r.nodes, m.nodes);
  EXPECT_EQ(r.tets, m.tets);
}

// A .msh in Gmsh's older ASCII format, with one tet listed in negative order: reoriented.
TEST(Mesher, HandWrittenMsh22IsReoriented) {
  TempDir dir;
  const std::string msh = dir.write("t.msh",
                                    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n5\n"
                                    "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n9 7 7 7\n$EndNodes\n"
                                    "$Elements\n1\n1 4 2 0 1 1 3 2 4\n$EndElements\n");
  const TetMesh m = mesh_specimen(file(msh));
  ASSERT_EQ(m.tets.size(), 1u);
  ASSERT_EQ(m.nodes.size(), 4u);  // node 9 is used by no tet
  EXPECT_NEAR(tet_volume(m, 0), 1.0 / 6, 1e-15);
  EXPECT_EQ(m.nodes[1], Vec3(1, 0, 0));
}

TEST(Mesher, DeterministicBoxAndCylinder) {
  const TetMesh a = mesh_specimen(box());
  const TetMesh b = mesh_specimen(box());
  EXPECT_EQ(a.nodes, b.nodes);
  EXPECT_EQ(a.tets, b.tets);
  SpecimenConfig c;
  c.shape = SpecimenShape::cylinder;
  const TetMesh x = mesh_specimen(c), y = mesh_specimen(c);
  EXPECT_EQ(x.nodes, y.nodes);
  EXPECT_EQ(x.tets, y.tets);
}

// gmsh::initialize sets the OpenMP thread count to 1 and the locale from the environment.
TEST(Mesher, LeavesTheThreadCountAndLocaleAsTheyWere) {
  const int threads = omp_get_max_threads();
  omp_set_num_threads(3);
  const std::string locale = std::setlocale(LC_ALL, nullptr);
  mesh_specimen(box(0.2, 0.1, 0.1));
  EXPECT_EQ(omp_get_max_threads(), 3);
  EXPECT_EQ(std::string(std::setlocale(LC_ALL, nullptr)), locale);
  omp_set_num_threads(threads);
}

TEST(MesherRefuses, UnknownExtension) {
  const std::string e = input_error([] { mesh_specimen(file("part.stl")); });
  EXPECT_CONTAINS(e, "specimen.file 'part.stl': unknown extension '.stl'");
  EXPECT_CONTAINS(e, ".geo");
}

TEST(MesherRefuses, MissingFileAndShape) {
  EXPECT_CONTAINS(input_error([] { mesh_specimen(file("/nonexistent/part.geo")); }),
                  "specimen.file '/nonexistent/part.geo': cannot read the file");
  EXPECT_CONTAINS(input_error([] { mesh_specimen(file("")); }), "specimen.file");
  SpecimenConfig s;  // an unknown shape cannot reach the mesher: the input stage refuses the word
  s.shape = SpecimenShape::packing;
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(s); }), "specimen.shape");
}

TEST(MesherRefuses, BadSizes) {
  EXPECT_CONTAINS(input_error([] { mesh_specimen(box(0.45, 0, 0.2)); }), "specimen.size");
  SpecimenConfig s = box();
  s.tets_per_width = 0;
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(s); }), "specimen.tets_per_width");
  s.tets_per_width = 4;
  s.element_size = -1;
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(s); }), "specimen.element_size");
  s.element_size = 1e-4;  // about 1.6e11 tets
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(s); }), "specimen.element_size: an element size of 0.0001 m");
  s.shape = SpecimenShape::cylinder;
  s.element_size.reset();
  s.diameter = -0.1;
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(s); }), "specimen.diameter");
}

TEST(MesherRefuses, MshWithOnlyTriangles) {
  TempDir dir;
  const std::string msh = dir.write("s.msh",
                                    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n"
                                    "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 1 1 0\n$EndNodes\n"
                                    "$Elements\n2\n1 2 2 0 1 1 2 3\n2 2 2 0 1 2 4 3\n$EndElements\n");
  const std::string e = input_error([&] { mesh_specimen(file(msh)); });
  EXPECT_CONTAINS(e, "specimen.file '" + msh + "': the file has no tetrahedra (only a surface mesh)");
}

TEST(MesherRefuses, MshWithAFlatTet) {
  TempDir dir;
  const std::string msh = dir.write("f.msh",
                                    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n4\n"
                                    "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 1 1 0\n$EndNodes\n"
                                    "$Elements\n1\n1 4 2 0 1 1 2 3 4\n$EndElements\n");
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(file(msh)); }), "inverted or flat");
}

TEST(MesherRefuses, MshWithSecondOrderTets) {
  TempDir dir;
  const std::string msh = dir.write("q.msh",
                                    "$MeshFormat\n2.2 0 8\n$EndMeshFormat\n$Nodes\n10\n"
                                    "1 0 0 0\n2 1 0 0\n3 0 1 0\n4 0 0 1\n5 0.5 0 0\n6 0.5 0.5 0\n"
                                    "7 0 0.5 0\n8 0 0 0.5\n9 0 0.5 0.5\n10 0.5 0 0.5\n$EndNodes\n"
                                    "$Elements\n1\n1 11 2 0 1 1 2 3 4 5 6 7 8 9 10\n$EndElements\n");
  const std::string e = input_error([&] { mesh_specimen(file(msh)); });
  EXPECT_CONTAINS(e, "Gmsh type 11");
  EXPECT_CONTAINS(e, "Mesh.ElementOrder = 1");
}

TEST(MesherRefuses, GeoWithoutAVolume) {
  TempDir dir;
  const std::string geo = dir.write("r.geo", "SetFactory(\"OpenCASCADE\");\nRectangle(1) = {0, 0, 0, 1, 1};\n");
  EXPECT_CONTAINS(input_error([&] { mesh_specimen(file(geo)); }), "the geometry defines no volume");
}

// A syntax error makes Gmsh throw and leaves it unusable until finalised: the next call still works.
TEST(MesherRefuses, GeoSyntaxErrorThenMeshingStillWorks) {
  TempDir dir;
  const std::string geo = dir.write("bad.geo", "Point(1) = {0, 0, 0;\n");
  const std::string e = input_error([&] { mesh_specimen(file(geo)); });
  EXPECT_CONTAINS(e, "specimen.file '" + geo + "': Gmsh failed while reading the geometry");
  EXPECT_CONTAINS(e, "syntax error");
  const TetMesh m = mesh_specimen(box(0.2, 0.1, 0.1));
  EXPECT_NEAR(total_volume(m), 0.002, 1e-9 * 0.002);
}

}  // namespace
}  // namespace cdem
