// The calibration's fits and root finder on analytic responses: the alpha, beta, gamma of Eq. 2
// recovered from exact nu(kappa) and E(kappa), and roots of monotone functions found, refused when
// out of reach, and non-monotone responses stopped.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/calibrate.hpp"
#include "calibration/elastic_identification.hpp"
#include "calibration/monotone_root.hpp"
#include "core/error.hpp"

namespace cdem {
namespace {

std::vector<StiffnessRatioPoint> exact_points(const MicroMacro& m, double noise = 0) {
  std::vector<StiffnessRatioPoint> out;
  int k = 0;
  for (double kappa : {0.0, 0.2, 0.4, 0.6, 0.8, 1.0}) {
    const double wobble = noise * ((k++ % 2) ? 1 : -1);
    out.push_back({kappa, 30e9 * (m.beta + m.gamma * kappa) / (m.alpha + kappa) * (1 + wobble),
                   (1 - kappa) / (m.alpha + kappa) + wobble * 0.01});
  }
  return out;
}

TEST(MicroMacroFit, RecoversTheCoefficientsOfExactResponses) {
  for (const MicroMacro m : {MicroMacro{4.24, 3.4524, 5.04}, MicroMacro{3.95, 2.86, 4.78}}) {
    const MicroMacroFit fit = fit_micro_macro(exact_points(m), 30e9);
    EXPECT_NEAR(fit.coefficients.alpha, m.alpha, 1e-12);
    EXPECT_NEAR(fit.coefficients.beta, m.beta, 1e-9);
    EXPECT_NEAR(fit.coefficients.gamma, m.gamma, 1e-9);
    EXPECT_LT(fit.rms_poisson, 1e-12);
    EXPECT_LT(fit.rms_modulus, 1e-12);
  }
  // Scatter of 1 % in E and 0.01 in nu moves the coefficients a little and shows in the residuals.
  const MicroMacroFit noisy = fit_micro_macro(exact_points({4.24, 3.4524, 5.04}, 0.01), 30e9);
  EXPECT_NEAR(noisy.coefficients.alpha, 4.24, 0.3);
  EXPECT_GT(noisy.rms_poisson, 5e-5);
}

TEST(MicroMacroFit, RefusesTooFewPoints) {
  auto pts = exact_points({4.24, 3.4524, 5.04});
  pts.resize(2);
  EXPECT_THROW(fit_micro_macro(pts, 30e9), InputError);
  std::vector<StiffnessRatioPoint> same = {{0.2, 3e10, 0.2}, {0.2, 3e10, 0.2}, {0.2, 3e10, 0.2}};
  EXPECT_THROW(fit_micro_macro(same, 30e9), InputError);
}

TEST(MonotoneRoot, ProportionalResponseIsSolvedInTwoEvaluations) {
  RootProblem p{"T", "ft", 4.7, 0.5, 20, 2.0, 0.01, 8, true};
  int calls = 0;
  const RootResult r = find_monotone_root(p, [&](double x) { ++calls; return 1.29 * x; });
  EXPECT_TRUE(r.converged);
  EXPECT_EQ(calls, 2);
  EXPECT_NEAR(r.best.x, 4.7 / 1.29, 1e-12);
}

TEST(MonotoneRoot, CurvedAndFallingResponsesConverge) {
  RootProblem p{"C0", "fc", 67, 1, 200, 14, 0.01, 12, true};
  const RootResult rising = find_monotone_root(p, [](double x) { return 40 + 10 * std::log(x); });
  EXPECT_TRUE(rising.converged);
  EXPECT_NEAR(40 + 10 * std::log(rising.best.x), 67, 0.67);
  p = {"zeta", "brittleness", 0.5, 0.5, 50, 13, 0.01, 12, false};
  const RootResult falling = find_monotone_root(p, [](double x) { return 1 / (1 + 0.2 * x); });
  EXPECT_TRUE(falling.converged);
  EXPECT_NEAR(falling.best.x, 5.0, 0.2);
}

TEST(MonotoneRoot, UnreachableTargetNamesTheRangeReached) {
  RootProblem p{"material.tension_cutoff", "ft", 100, 0.5, 20, 3.65, 0.01, 10, true};
  try {
    find_monotone_root(p, [](double x) { return std::min(2.0 * x, 30.0); });
    FAIL() << "an unreachable target was accepted";
  } catch (const RootError& e) {
    EXPECT_TRUE(e.unreachable());
    EXPECT_NE(std::string(e.what()).find("out of reach"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("material.tension_cutoff in [0.5, 20]"), std::string::npos) << e.what();
  }
}

TEST(MonotoneRoot, NonMonotoneResponseStops) {
  RootProblem p{"eta", "D0.5", 6, 0.1, 20, 4, 0.001, 12, true};
  try {  // 4 -> 4, then 6 -> 4, then 5 -> 5: up, then down
    find_monotone_root(p, [](double x) { return x < 5 ? x : 10 - x; });
    FAIL() << "a non-monotone response went unnoticed";
  } catch (const RootError& e) {
    EXPECT_FALSE(e.unreachable());
    EXPECT_NE(std::string(e.what()).find("not monotone"), std::string::npos) << e.what();
  }
}

// A response with scatter: the D0.5 (1e-3) that R30A7 dry gave at eta = 5, 12.7, 10.5, 8.7 in that
// order. Without a noise allowance the last reversal stops the search; with twice the tolerance
// (2 x 10 % of the target, as the ductility stage allows) it goes on to a point within the tolerance.
TEST(MonotoneRoot, ScatterWithinTheNoiseAllowanceIsNotANonMonotoneResponse) {
  const std::vector<double> measured = {0.612, 1.95, 1.73, 1.89};
  auto replay = [&](int& calls) {
    return [&](double x) { return calls < 4 ? measured[calls++] : (++calls, 0.612 + (x - 5) * 0.30); };
  };
  int calls = 0;
  RootProblem p{"eta", "D0.5", 1.56, 0.5, 20, 5, 0.10, 12, true, 0.0};
  EXPECT_THROW(find_monotone_root(p, replay(calls)), RootError);
  EXPECT_EQ(calls, 4);
  calls = 0;
  p.noise = 2 * 0.10 * 1.56;
  const RootResult r = find_monotone_root(p, replay(calls));
  EXPECT_TRUE(r.converged);
  EXPECT_GT(calls, 4);
  EXPECT_NEAR(r.best.y, 1.56, 0.156);
}

TEST(MonotoneRoot, StopsAtTheEvaluationCapWithTheBestPoint) {
  RootProblem p{"x", "y", 10, 0, 100, 1, 1e-9, 3, false};
  const RootResult r = find_monotone_root(p, [](double x) { return x * x * x; });
  EXPECT_FALSE(r.converged);
  EXPECT_EQ(r.samples.size(), 3u);
  for (const RootSample& s : r.samples) EXPECT_LE(std::abs(r.best.y - 10), std::abs(s.y - 10));
}

// The final check of a calibration: a target that a later stage moved past its tolerance is named
// (R30A7 wet once ended with G_F +11.9 % against 10 % and said converged), one within is not, and
// a stage not run checks nothing.
TEST(CalibrationOutcome, TheFinalTestsNameEachTargetOutsideItsTolerance) {
  CalibrationTargets t;
  t.young_modulus = 30e9, t.poisson_ratio = 0.2, t.compressive_strength = 67e6, t.tensile_strength = 4.7e6;
  t.fracture_energy = 150, t.ductility_D05 = 1.45e-3;
  const CalibrationConfig tol;  // 1 % on E, nu, fc, ft; 10 % on G_F and D0.5
  Measured elastic, compression, tension;
  elastic.young_modulus = 30.2e9, elastic.poisson_ratio = 0.2;    // +0.67 %: within
  compression.peak_stress = 67.5e6, compression.ductility_D05 = 1.3e-3;  // fc +0.75 %, D0.5 -10.3 %
  tension.peak_stress = 4.7e6, tension.fracture_energy = 150 * 1.119;    // G_F +11.9 %
  const std::vector<std::string> all = {"elastic", "strength", "ductility"};
  const auto missed = targets_missed(all, t, tol, elastic, compression, tension);
  ASSERT_EQ(missed.size(), 2u);
  EXPECT_NE(missed[0].find("G_F"), std::string::npos);
  EXPECT_NE(missed[0].find("+11.90 %"), std::string::npos);
  EXPECT_NE(missed[1].find("D0.5"), std::string::npos);
  // Without the ductility stage D0.5 is not a calibrated target.
  EXPECT_EQ(targets_missed({"elastic", "strength"}, t, tol, elastic, compression, tension).size(), 1u);
  // Within every tolerance: nothing missed.
  tension.fracture_energy = 150 * 1.09;
  compression.ductility_D05 = 1.45e-3 * 0.95;
  EXPECT_TRUE(targets_missed(all, t, tol, elastic, compression, tension).empty());
  // The elastic stage alone checks E and nu only, and each by its own tolerance.
  elastic.poisson_ratio = 0.2 * 1.011;
  const auto nu = targets_missed({"elastic"}, t, tol, elastic, std::nullopt, std::nullopt);
  ASSERT_EQ(nu.size(), 1u);
  EXPECT_EQ(nu[0].rfind("nu ", 0), 0u);
}

}  // namespace
}  // namespace cdem
