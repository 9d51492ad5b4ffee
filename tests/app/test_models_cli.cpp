// The interaction model is chosen by the key material.model, in a law file as in a case file:
// `cdem law` drives the linear contact model through the same path, and bad choices are bad input.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <sstream>
#include <string>
#include <vector>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream in(text);
  std::string line;
  while (std::getline(in, line)) {
    std::vector<std::string> cells;
    std::istringstream cells_in(line);
    std::string cell;
    while (std::getline(cells_in, cell, ',')) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

// examples/law_contact.yaml: Ra = 6 mm, Rb = 4 mm, 1 um apart, approach by 3 um in 300 steps, slide
// 30 um along y, roll, separate; C50 material, Phi_c = 30 degrees.
TEST(ModelsCli, LawDrivesTheLinearContactModel) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "law " + quote(example("law_contact.yaml")) +
                                            " -o out --set material.model=linear_contact");
  ASSERT_EQ(r.status, 0) << describe(r);
  const auto rows = csv_rows(read_text(dir.path() / "out" / "law.csv"));
  ASSERT_GT(rows.size(), 2000u);
  const std::vector<std::string>& head = rows[0];
  ASSERT_EQ(head[10], "fn");
  ASSERT_EQ(head[17], "state");
  // Eq. 2 at D = Ra + Rb = 10 mm, Sint = pi (4 mm)^2, E = 30 GPa, nu = 0.2, alpha beta gamma of the MTL.
  const double a = 4.4, b = 3.34, g = 4.57, nu = 0.2;
  const double kn = 30e9 * std::numbers::pi * 16e-6 / 0.010 * (1 + a) / (b * (1 + nu) + g * (1 - a * nu));
  const double tan_phi = std::tan(30 * std::numbers::pi / 180);
  double max_ratio = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    const auto& row = rows[i];
    const std::string& state = row[17];
    ASSERT_TRUE(state == "none" || state == "contact") << "row " << i << ": " << state;
    for (int c = 14; c < 17; ++c) ASSERT_EQ(std::stod(row[c]), 0.0) << "no rolling moment, row " << i;
    const double fn = std::stod(row[10]);
    const double fs = std::hypot(std::stod(row[11]), std::stod(row[12]), std::stod(row[13]));
    if (i <= 300) {  // the approach: Fn = Kn overlap, overlap = 3 um i/300 - 1 um
      const double overlap = 3e-6 * static_cast<double>(i - 1) / 300 - 1e-6;
      EXPECT_NEAR(fn, overlap > 0 ? kn * overlap : 0.0, 1e-6 * kn * 2e-6) << "row " << i;
    }
    if (fn > 0) max_ratio = std::max(max_ratio, fs / fn);
  }
  EXPECT_NEAR(max_ratio, tan_phi, 1e-9) << "the slide reaches the Coulomb cap and never passes it";
  EXPECT_EQ(rows.back()[17], "none");
}

TEST(ModelsCli, ACohesiveLinkOfAModelWithoutBondsIsBadInput) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "law " + quote(example("law_tension_softening.yaml")) +
                                            " -o out --set material.model=linear_contact");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("link = cohesive"), std::string::npos) << r.err;
}

TEST(ModelsCli, AnUnknownModelNamesTheModelsThereAre) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "law " + quote(example("law_contact.yaml")) + " -o out --set material.model=hertz");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("material.model"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("cohesive_mtl, linear_contact"), std::string::npos) << r.err;
}

// A run of the small C50 specimen with the linear contact model: no bonds, so nothing breaks and the
// unconfined prism carries almost nothing (its friction alone holds it: tens of kPa, where the
// paper's model with the same stiffnesses carries about 50 MPa).
TEST(ModelsCli, RunSelectsTheModelByItsKey) {
  TempDir dir;
  const CliRun r = run_cdem(dir.path(), "run " + quote(example("c50_small.yaml")) +
                                            " -o out -q --threads 1 --set material.model=linear_contact"
                                            " --set test.type=compression --set output.curve_every_strain=1e-6");
  ASSERT_EQ(r.status, 0) << describe(r);
  const std::string summary = read_text(dir.path() / "out" / "summary.json");
  EXPECT_NE(summary.find("\"interaction_model\": \"linear_contact\""), std::string::npos) << summary.substr(0, 300);
  const auto rows = csv_rows(read_text(dir.path() / "out" / "compression" / "curve.csv"));
  ASSERT_GT(rows.size(), 10u);
  ASSERT_EQ(rows[0][3], "stress_axial");
  ASSERT_EQ(rows[0][5], "broken_links");
  double peak = 0;
  for (std::size_t i = 1; i < rows.size(); ++i) {
    peak = std::max(peak, std::stod(rows[i][3]));
    EXPECT_EQ(rows[i][5], "0") << "row " << i;
  }
  EXPECT_GT(peak, 0.0);
  EXPECT_LT(peak, 1e6) << "a cohesionless prism must not carry MPa";
}

}  // namespace
}  // namespace cdem
