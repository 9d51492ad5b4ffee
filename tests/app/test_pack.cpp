// End-to-end `cdem pack` on small box specimens: the three output files, the report's keys and
// values against the packing itself, a real VTK reader on packing.vtu, and determinism by seed.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "io/packing_csv.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

const char* small_box = R"(specimen:
  shape: box
  size: [0.12, 0.06, 0.06]
  tets_per_width: 3
  platen_thickness: 0.01
)";

CliRun pack(const TempDir& dir, const std::string& out, const std::string& extra = "") {
  return run_cdem(dir.path(), "pack case.yaml -o " + out + " " + extra);
}

TEST(CliPack, WritesThePackingItsReportAndAParaViewFile) {
  TempDir dir;
  dir.write("case.yaml", small_box);
  const CliRun r = pack(dir, "out");
  ASSERT_EQ(r.status, 0) << describe(r);
  const SpherePacking p = read_packing_csv((dir.path() / "out/packing.csv").string());
  const auto report = nlohmann::json::parse(read_text(dir.path() / "out/packing_report.json"));
  for (const char* key : {"n_particles", "radius_min", "radius_mean", "radius_max", "compactness", "lambda",
                          "coordination", "coordination_interior", "fabric_eigenvalues", "seconds"})
    EXPECT_TRUE(report.contains(key)) << key;
  ASSERT_EQ(report["n_particles"].get<std::size_t>(), p.size());
  const auto [lo, hi] = std::minmax_element(p.radius.begin(), p.radius.end());
  EXPECT_DOUBLE_EQ(report["radius_min"].get<double>(), *lo);
  EXPECT_DOUBLE_EQ(report["radius_max"].get<double>(), *hi);
  double solid = 0;
  for (double rr : p.radius) solid += 4.0 / 3.0 * M_PI * rr * rr * rr;
  EXPECT_NEAR(report["compactness"].get<double>(), solid / (0.12 * 0.06 * 0.06), 1e-9);
  EXPECT_NEAR(report["coordination_interior"].get<double>(), 12.0, 0.05);
  EXPECT_EQ(report["coordination_over"], "interior");
  std::size_t in_bands = 0;
  for (const auto& band : report["coordination_profile"]) in_bands += band["n_particles"].get<std::size_t>();
  EXPECT_EQ(in_bands, p.size());
  for (double e : report["fabric_eigenvalues"]) EXPECT_GT(e, 0.0);
  const double tolerance = 1e-4 * *lo;  // the packing's overlap tolerance, 1e-4 rmin
  for (std::size_t i = 0; i < p.size(); ++i)  // every sphere inside the box
    for (int k = 0; k < 3; ++k) {
      const double size = k == 0 ? 0.12 : 0.06;
      ASSERT_GE(p.centre[i][k] - p.radius[i], -tolerance) << i;
      ASSERT_LE(p.centre[i][k] + p.radius[i], size + tolerance) << i;
    }
}

TEST(CliPack, ParaViewFileReadsBackWithVtk) {
  if (std::system("/usr/bin/python3 -c 'import vtk' >/dev/null 2>&1") != 0) GTEST_SKIP() << "python3-vtk9 missing";
  TempDir dir;
  dir.write("case.yaml", small_box);
  ASSERT_EQ(pack(dir, "out").status, 0);
  const auto report = nlohmann::json::parse(read_text(dir.path() / "out/packing_report.json"));
  const std::string script =
      "import vtk\n"
      "r = vtk.vtkXMLUnstructuredGridReader(); r.SetFileName('out/packing.vtu'); r.Update()\n"
      "g = r.GetOutput(); d = g.GetPointData()\n"
      "print(g.GetNumberOfPoints(), g.GetNumberOfCells(), d.GetArray('radius').GetRange()[0], d.GetArray('group').GetRange()[1])\n";
  dir.write("read.py", script);
  const std::string cmd = "cd " + quote(dir.path().string()) + " && /usr/bin/python3 read.py > read.out";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  std::istringstream in(read_text(dir.path() / "read.out"));
  std::size_t points = 0, cells = 0;
  double r_min = 0, max_group = 0;
  in >> points >> cells >> r_min >> max_group;
  const std::size_t n = report["n_particles"], links = report["n_links"];
  EXPECT_EQ(points, n);
  EXPECT_EQ(cells, n + links);  // one vertex per sphere, one line per link
  EXPECT_NEAR(r_min, report["radius_min"].get<double>(), 1e-8);
  EXPECT_EQ(max_group, 2.0);  // both platens present
}

// The seed draws the radii of the edge spheres that exceed rmax (docs/model.md 3 step 4), which the
// unstructured mesh's long edges have; the structured grid's edges have none, so there the seed
// leaves the packing as it is.
TEST(CliPack, SameSeedSameBytesOtherSeedOtherPacking) {
  TempDir dir;
  dir.write("case.yaml", small_box);
  for (const std::string mesh : {"structured", "unstructured"}) {
    const std::string set = " --set specimen.box_mesh=" + mesh;
    ASSERT_EQ(pack(dir, "a", set).status, 0);
    ASSERT_EQ(pack(dir, "b", set).status, 0);
    ASSERT_EQ(pack(dir, "c", "--set specimen.seed=7" + set).status, 0);
    const std::string a = read_text(dir.path() / "a/packing.csv");
    EXPECT_EQ(a, read_text(dir.path() / "b/packing.csv")) << mesh;
    if (mesh == "unstructured") {
      EXPECT_NE(a, read_text(dir.path() / "c/packing.csv"));
    }
  }
}

TEST(CliPack, RefusesAMissingGeometryFile) {
  TempDir dir;
  dir.write("case.yaml", "specimen: {shape: mesh, file: nowhere.geo}\n");
  const CliRun r = pack(dir, "out");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("specimen.file"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cdem
