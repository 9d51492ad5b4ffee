// The calibration on the small C50 specimen with loose tolerances (the CI's calibration): every stage
// meets its targets, the written calibrated.yaml gives the achieved values again when run, and a
// resumed calibration reads back its tests and ends on the same parameters, bit for bit.
#include <gtest/gtest.h>

#include <filesystem>
#include <fstream>

#include "calibration/calibrate.hpp"
#include "calibration/evaluator.hpp"
#include "core/floating_point.hpp"
#include "input/case_writer.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {

namespace fs = std::filesystem;

const std::string small_case = CDEM_SOURCE_DIR "/examples/c50_small.yaml";
const std::vector<std::string> loose = {
    "output.progress_every_seconds=0",
    "test.stop.post_peak_stress_ratio_tension=0.1",
    "calibration.stages=[elastic, strength, ductility]",
    "calibration.stiffness_ratios=[0, 0.5, 1]",
    "calibration.tolerance={young_modulus: 0.03, poisson_ratio: 0.03, compressive_strength: 0.03, "
    "tensile_strength: 0.03, fracture_energy: 0.2, ductility_D05: 0.25}",
    "targets.ductility_D05=1.0e-3",
    "targets.compressive_strength=60e6"};  // within the small specimen's reach at eta = 5 (fc saturates near 65 MPa)

struct Calibrated {
  CalibrationTargets targets;
  CalibrationOutcome outcome;
  std::size_t tests = 0, reused = 0;
};

Calibrated calibrate_small(const fs::path& dir, bool resume) {
  flush_subnormals_to_zero();
  const Case c = load_case(small_case, loose);
  Calibrated out;
  out.targets = calibration_targets(c);
  Evaluator ev(c, pack_specimen(c), dir.string(), "small C50, loose tolerances", c.calibration.max_runs, resume);
  out.outcome = calibrate(ev, out.targets, [](const std::string&) {});
  out.tests = ev.evaluations().size();
  for (const Evaluation& e : ev.evaluations()) out.reused += e.reused;
  return out;
}

const Calibrated& first_calibration() {
  static const Calibrated c = calibrate_small(fs::temp_directory_path() / "cdem_calibration_small", false);
  return c;
}

bool within(double value, double target, double tolerance) { return std::abs(value - target) <= tolerance * target; }

TEST(Calibration, TheSmallSpecimenMeetsEveryTargetWithinTheLooseTolerances) {
  const Calibrated& c = first_calibration();
  ASSERT_TRUE(c.outcome.converged) << c.outcome.stopped;
  ASSERT_TRUE(c.outcome.elastic && c.outcome.compression && c.outcome.tension);
  EXPECT_TRUE(within(c.outcome.elastic->young_modulus, 30e9, 0.03));
  EXPECT_TRUE(within(c.outcome.elastic->poisson_ratio, 0.20, 0.03));
  EXPECT_TRUE(within(c.outcome.compression->peak_stress, 60e6, 0.03));
  EXPECT_TRUE(within(c.outcome.tension->peak_stress, 4.7e6, 0.03));
  ASSERT_TRUE(c.outcome.tension->fracture_energy && c.outcome.compression->ductility_D05);
  EXPECT_TRUE(within(*c.outcome.tension->fracture_energy, c.targets.fracture_energy, 0.2));
  EXPECT_TRUE(within(*c.outcome.compression->ductility_D05, 1.0e-3, 0.25));
  EXPECT_TRUE(c.targets.fracture_energy_estimated);  // fib Model Code 2010, 73 fcm^0.18
  EXPECT_NEAR(c.targets.fracture_energy, 73 * std::pow(60.0, 0.18), 1e-9);
  // The fit describes the identification tests: nu(kappa) = (1 - kappa) / (alpha + kappa) within 0.01.
  EXPECT_LT(c.outcome.elastic_fit.rms_poisson, 0.01);
  EXPECT_GT(c.outcome.elastic_fit.coefficients.alpha, 3.0);
  EXPECT_LT(c.outcome.elastic_fit.coefficients.alpha, 5.5);
}

TEST(Calibration, TheCalibratedCaseGivesTheAchievedValuesWhenRun) {
  const Calibrated& c = first_calibration();
  ASSERT_TRUE(c.outcome.converged);
  const fs::path file = fs::temp_directory_path() / "cdem_calibration_small" / "calibrated.yaml";
  std::ofstream(file) << case_with_material(small_case, loose, c.outcome.material, {"elastic", "compression", "tension"}, "");
  const Case run = load_case(file.string());
  const SpecimenBuild b = build_specimen(run);
  for (TestKind kind : {TestKind::elastic, TestKind::compression, TestKind::tension}) {
    UniaxialTest test(b.assembly, run, kind);
    while (!test.advance(1u << 20, {})) {
    }
    const TestResult r = test.result();
    const Measured& expected = kind == TestKind::elastic ? *c.outcome.elastic
                               : kind == TestKind::compression ? *c.outcome.compression
                                                               : *c.outcome.tension;
    EXPECT_EQ(r.young_modulus, expected.young_modulus) << to_string(kind);
    EXPECT_EQ(r.poisson_ratio, expected.poisson_ratio) << to_string(kind);
    EXPECT_EQ(r.peak_stress, expected.peak_stress) << to_string(kind);
    EXPECT_EQ(r.ductility_D05, expected.ductility_D05) << to_string(kind);
    EXPECT_EQ(r.fracture_energy, expected.fracture_energy) << to_string(kind);
  }
}

TEST(Calibration, AResumedCalibrationReadsBackItsTestsAndEndsOnTheSameParameters) {
  const Calibrated& first = first_calibration();
  ASSERT_TRUE(first.outcome.converged);
  const Calibrated again = calibrate_small(fs::temp_directory_path() / "cdem_calibration_small", true);
  EXPECT_EQ(again.reused, again.tests);
  EXPECT_EQ(again.tests, first.tests);
  EXPECT_EQ(material_json(again.outcome.material), material_json(first.outcome.material));
}

}  // namespace
}  // namespace cdem
