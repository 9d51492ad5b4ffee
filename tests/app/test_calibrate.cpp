// `cdem calibrate` on bad input: the missing targets named (exit 2, before any test), a Poisson's
// ratio the packing cannot reach refused with the range the identification tests gave (exit 2),
// and calibration.json written with the tests that ran; a bad calibration key names itself.
#include <gtest/gtest.h>

#include <fmt/format.h>
#include <nlohmann/json.hpp>

#include "app/cli_runner.hpp"
#include "io/yaml_test_files.hpp"

namespace cdem {
namespace {

using test::TempDir;

// A few hundred DEs: an elastic test takes a fraction of a second.
const char* tiny_case = R"(specimen:
  shape: box
  size: [0.12, 0.06, 0.06]
  element_size: 0.04
  platen_thickness: 0.012
targets:
  young_modulus: 30e9
  poisson_ratio: 0.2
  compressive_strength: 67e6
  tensile_strength: 4.7e6
test:
  strain_rate: 0.5
calibration:
  stiffness_ratios: [0, 0.5, 1]
output:
  progress_every_seconds: 0
)";

void write(const fs::path& file, const std::string& text) { std::ofstream(file) << text; }

// The elastic stage alone on the tiny case, with tolerances its few hundred DEs can meet.
const std::string elastic_calibration = "calibrate tiny.yaml -q --set \"calibration.stages=[elastic]\" "
                                        "--set calibration.tolerance.poisson_ratio=0.05 "
                                        "--set calibration.tolerance.young_modulus=0.05";

TEST(CalibrateCommand, MissingTargetsAreNamedBeforeAnyTest) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const CliRun r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set targets.tensile_strength=null "
                                        "--set targets.young_modulus=null");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("targets.young_modulus, targets.tensile_strength"), std::string::npos) << r.err;
  EXPECT_FALSE(fs::exists(dir.path() / "out/evaluations"));
}

TEST(CalibrateCommand, AnUnreachablePoissonRatioGivesTheRangeReached) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const CliRun r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set targets.poisson_ratio=0.35 --threads 1");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("targets.poisson_ratio = 0.35 is out of reach"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("gave nu from"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_text(dir.path() / "out/calibration.json"));
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_EQ(j["evaluations"].size(), 3u);  // the three identification tests
}

// The elastic stage on one and two threads: the same tests, so the same parameters, bit for bit; and
// the calibrated case it writes loads back with them.
TEST(CalibrateCommand, TheThreadCountDoesNotChangeTheParameters) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const std::string& args = elastic_calibration;
  const CliRun one = run_cdem(dir.path(), args + " -o one --threads 1");
  ASSERT_EQ(one.status, 0) << describe(one);
  const CliRun two = run_cdem(dir.path(), args + " -o two --threads 2");
  ASSERT_EQ(two.status, 0) << describe(two);
  const auto a = nlohmann::json::parse(read_text(dir.path() / "one/calibration.json"));
  const auto b = nlohmann::json::parse(read_text(dir.path() / "two/calibration.json"));
  EXPECT_EQ(a["parameters"], b["parameters"]);
  EXPECT_EQ(a["achieved"]["young_modulus"], b["achieved"]["young_modulus"]);
  EXPECT_NE(a["parameters"]["micro_macro"]["alpha"].get<double>(), 4.4);  // identified, not the default
  EXPECT_TRUE(fs::exists(dir.path() / "one/elastic_fit.png"));
  const std::string yaml = read_text(dir.path() / "one/calibrated.yaml");
  EXPECT_NE(yaml.find(fmt::format("alpha: {:.17g}", a["parameters"]["micro_macro"]["alpha"].get<double>())),
            std::string::npos) << yaml;
}

// calibration.seeds: the elastic stage fits the mean over three packings; calibration.json gives the
// seeds and the sd beside each target, the mean is that of the seeds' own tests, and the report and
// the calibrated case name the seeds. A specimen whose packing ignores its seed calibrates on one.
TEST(CalibrateCommand, AnEnsembleFitsTheMeanOverTheSeeds) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const std::string args = elastic_calibration + " --threads 1 --set calibration.seeds=3";
  const CliRun r = run_cdem(dir.path(), args + " -o three");
  ASSERT_EQ(r.status, 0) << describe(r);
  const auto j = nlohmann::json::parse(read_text(dir.path() / "three/calibration.json"));
  EXPECT_EQ(j["seeds"], nlohmann::json::array({1, 2, 3}));
  ASSERT_TRUE(j["sd"]["young_modulus"].is_number());
  EXPECT_GT(j["sd"]["young_modulus"].get<double>(), 0.0);  // three different packings
  EXPECT_NEAR(j["achieved"]["young_modulus"].get<double>(), 30e9, 0.05 * 30e9);
  // The last evaluation is the final elastic test on the three packings: its E is their mean.
  const auto& last = j["evaluations"].back();
  ASSERT_EQ(last["member_keys"].size(), 3u);
  double sum = 0;
  for (const auto& key : last["member_keys"])
    sum += nlohmann::json::parse(read_text(dir.path() / "three/evaluations" / (key.get<std::string>() + ".json")))
               ["measured"]["young_modulus"].get<double>();
  EXPECT_DOUBLE_EQ(last["measured"]["young_modulus"].get<double>(), sum / 3);
  EXPECT_DOUBLE_EQ(j["achieved"]["young_modulus"].get<double>(), sum / 3);
  EXPECT_NE(read_text(dir.path() / "three/report.md").find("seeds 1, 2, 3"), std::string::npos);
  EXPECT_NE(read_text(dir.path() / "three/calibrated.yaml").find("seeds 1, 2, 3"), std::string::npos);

  const CliRun exact = run_cdem(dir.path(), args + " -o exact --set specimen.mesh_jitter=0");
  ASSERT_EQ(exact.status, 0) << describe(exact);
  EXPECT_NE(exact.err.find("packs the same spheres as seed 1"), std::string::npos) << exact.err;
  const auto k = nlohmann::json::parse(read_text(dir.path() / "exact/calibration.json"));
  EXPECT_EQ(k["seeds"], nlohmann::json::array({1}));
  EXPECT_TRUE(k["sd"]["young_modulus"].is_null());
}

// A calibration stopped by its cap in the first phase has results of the first seed only, and says so.
TEST(CalibrateCommand, AnEnsembleStoppedInItsFirstPhaseNamesTheFirstSeedOnly) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  const CliRun r = run_cdem(dir.path(), "calibrate tiny.yaml -q -o out --threads 1 --set \"calibration.stages=[elastic]\" "
                                        "--set calibration.seeds=3 --set calibration.max_runs=4");
  EXPECT_EQ(r.status, 1) << describe(r);
  EXPECT_NE(r.err.find("calibration.max_runs = 4 evaluations reached"), std::string::npos) << r.err;
  const auto j = nlohmann::json::parse(read_text(dir.path() / "out/calibration.json"));
  EXPECT_FALSE(j["converged"].get<bool>());
  EXPECT_EQ(j["seeds"], nlohmann::json::array({1}));
  for (const auto& e : j["evaluations"]) EXPECT_EQ(e["member_keys"].size(), 1u);
}

TEST(CalibrateCommand, BadCalibrationKeysNameThemselves) {
  TempDir dir;
  write(dir.path() / "tiny.yaml", tiny_case);
  CliRun r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set calibration.tolerance.young_modulu=0.02");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("did you mean 'young_modulus'"), std::string::npos) << r.err;
  r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set calibration.stiffness_ratios=[0.2,0.2,0.2]");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("at least 3 distinct"), std::string::npos) << r.err;
  r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set calibration.bounds.cohesion=[5e6,1e6]");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("calibration.bounds.cohesion"), std::string::npos) << r.err;
  r = run_cdem(dir.path(), "calibrate tiny.yaml -o out --set calibration.seeds=0");
  EXPECT_EQ(r.status, 2) << describe(r);
  EXPECT_NE(r.err.find("calibration.seeds"), std::string::npos) << r.err;
}

}  // namespace
}  // namespace cdem
