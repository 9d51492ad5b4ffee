// The virtual lab's physics on the small C50 specimen (examples/c50_small.yaml, about 2 100 DEs):
// what issue 4 asks the model to show, with tolerances that a wrong law or measurement breaks.
// Each run is done once per process and shared by the tests that read it.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <map>
#include <string>
#include <vector>

#include "core/floating_point.hpp"
#include "io/case.hpp"
#include "lab/specimen.hpp"
#include "lab/uniaxial_test.hpp"

namespace cdem {
namespace {

const std::string small_case = CDEM_SOURCE_DIR "/examples/c50_small.yaml";

struct LabRun {
  TestResult result;
  std::vector<CurveRow> curve;
  std::vector<double> damage, x;  // at the end, per DE; initial x of each DE
  double net_length = 0;
};

// kind and overrides identify a run; the specimen is built once per distinct overrides set.
const LabRun& run(TestKind kind, const std::vector<std::string>& overrides = {}) {
  static std::map<std::string, LabRun> done;
  std::string key = to_string(kind);
  for (const auto& o : overrides) key += " " + o;
  if (auto it = done.find(key); it != done.end()) return it->second;
  flush_subnormals_to_zero();
  std::vector<std::string> all = {"output.progress_every_seconds=0"};
  all.insert(all.end(), overrides.begin(), overrides.end());
  const Case c = load_case(small_case, all);
  const Assembly a = build_specimen(c).assembly;
  UniaxialTest test(a, c, kind);
  while (!test.advance(1000000, {})) {
  }
  LabRun r{test.result(), test.curve(), test.damage(), {}, uniaxial_geometry(a, c.specimen.platen_thickness).net_length};
  for (const Vec3& p : test.initial_positions()) r.x.push_back(p.x);
  return done.emplace(key, std::move(r)).first->second;
}

const std::vector<std::string> no_mtl = {"material.mtl.enabled=false"};

// Strain past the peak until the stress first falls to half of it.
double half_peak_span(const LabRun& r) {
  std::size_t peak = 0;
  for (std::size_t k = 0; k < r.curve.size(); ++k)
    if (r.curve[k].stress_axial > r.curve[peak].stress_axial) peak = k;
  for (std::size_t k = peak; k < r.curve.size(); ++k)
    if (r.curve[k].stress_axial <= 0.5 * r.curve[peak].stress_axial) return r.curve[k].strain_axial - r.curve[peak].strain_axial;
  return INFINITY;
}

// The interquartile range of x of the DEs that lost at least a third of their links.
double damaged_band_width(const LabRun& r) {
  std::vector<double> x;
  for (std::size_t i = 0; i < r.damage.size(); ++i)
    if (r.damage[i] >= 1.0 / 3.0) x.push_back(r.x[i]);
  if (x.size() < 8) return 0;
  std::sort(x.begin(), x.end());
  return x[3 * x.size() / 4] - x[x.size() / 4];
}

TEST(UniaxialPhysics, CompressionPeaksThenSoftensPastHalfThePeak) {
  const LabRun& r = run(TestKind::compression);
  EXPECT_EQ(r.result.stop_reason, "post_peak");
  ASSERT_TRUE(r.result.ductility_D05.has_value());
  EXPECT_GT(r.result.peak_strain, 1e-3);  // well past the elastic window
  EXPECT_LT(r.curve.back().stress_axial, 0.3 * r.result.peak_stress);
  // Compression breaks links mostly in tension (lateral splitting), some in shear.
  EXPECT_GT(r.result.broken_tensile, r.result.broken_shear);
  EXPECT_GT(r.result.broken_shear, 0u);
  EXPECT_GT(r.result.broken_tensile + r.result.broken_shear, r.result.links / 10);
}

TEST(UniaxialPhysics, TheMtlMakesTheCompressiveSofteningGradual) {
  // The paper's Fig. 9 (no MTL: steep drop) against Fig. 17 (MTL: gradual): issue 4 asks >= 1.5.
  const LabRun& with = run(TestKind::compression);
  const LabRun& without = run(TestKind::compression, no_mtl);
  ASSERT_TRUE(with.result.ductility_D05 && without.result.ductility_D05);
  EXPECT_GE(*with.result.ductility_D05 / *without.result.ductility_D05, 1.5)
      << "D0.5 with the MTL " << *with.result.ductility_D05 << ", without " << *without.result.ductility_D05;
  EXPECT_GT(with.result.peak_stress, without.result.peak_stress);  // rolling resistance also raises fc [P 5]
}

TEST(UniaxialPhysics, TensionIsBrittleAndHardlyChangedByTheMtl) {
  const LabRun& with = run(TestKind::tension);
  const LabRun& without = run(TestKind::tension, no_mtl);
  const LabRun& compression = run(TestKind::compression);
  EXPECT_EQ(with.result.stop_reason, "post_peak");
  EXPECT_NEAR(with.result.peak_stress / without.result.peak_stress, 1.0, 0.05);
  // Brittle: the stress halves within a strain small against the peak strain and the compressive D0.5.
  EXPECT_LT(half_peak_span(with), 0.3 * with.result.peak_strain);
  EXPECT_LT(half_peak_span(with), 0.2 * *compression.result.ductility_D05);
  // Almost every broken link failed in tension.
  EXPECT_GT(with.result.broken_tensile, 20 * with.result.broken_shear);
}

TEST(UniaxialPhysics, TensionLocalisesOnOnePlaneAndCompressionDamagesTheWholeSpecimen) {
  // Fig. 21: one rupture plane in tension, shear bands across the specimen in compression.
  const LabRun& tension = run(TestKind::tension);
  const LabRun& compression = run(TestKind::compression);
  const double tension_band = damaged_band_width(tension), compression_band = damaged_band_width(compression);
  EXPECT_GT(tension_band, 0.0);
  EXPECT_LT(tension_band, 0.2 * tension.net_length);
  EXPECT_GT(compression_band, 2 * tension_band);
}

TEST(UniaxialPhysics, CompressiveStrengthIsSeveralTimesTheTensileStrength) {
  // With the paper's parameters, calibrated on its packing, fc/ft is about 9 on ours
  // (docs/physics-notes.md): this guards the ratio's order.
  const double ratio = run(TestKind::compression).result.peak_stress / run(TestKind::tension).result.peak_stress;
  EXPECT_GT(ratio, 7.0);
  EXPECT_LT(ratio, 14.0);
}

// A concrete-like fc/ft (67 / 4.7 = 14.3) on this packing comes from its own parameters: the
// calibration test (test_calibration.cpp) reaches both strengths within 3 %.

TEST(UniaxialPhysics, TheTestsAreQuasiStatic) {
  for (TestKind kind : {TestKind::compression, TestKind::tension}) {
    const TestResult& r = run(kind).result;
    EXPECT_LT(r.max_reaction_difference, 0.02) << to_string(kind);
    EXPECT_LT(r.max_kinetic_ratio, 1e-3) << to_string(kind);
    EXPECT_TRUE(r.quasi_static) << to_string(kind);
  }
}

TEST(UniaxialPhysics, HalvingTheStrainRateChangesTheStrengthByLessThanTwoPercent) {
  const LabRun& base = run(TestKind::compression);
  const LabRun& slow = run(TestKind::compression, {"test.strain_rate=0.25"});
  EXPECT_NEAR(slow.result.peak_stress / base.result.peak_stress, 1.0, 0.02);
}

TEST(UniaxialPhysics, FixedPlatensRaiseTheCompressiveStrength) {
  // Lateral restraint at the ends confines the specimen (docs/model.md 2 "Platens").
  const LabRun& free = run(TestKind::compression);
  const LabRun& fixed = run(TestKind::compression, {"test.platen_lateral=fixed"});
  EXPECT_GT(fixed.result.peak_stress, 1.02 * free.result.peak_stress);
}

TEST(UniaxialPhysics, ElasticConstantsAreConcreteLikeAndBothTestsAgree) {
  const TestResult& c = run(TestKind::compression).result;
  const TestResult& t = run(TestKind::tension).result;
  // alpha, beta, gamma are the paper's, for its packing: E within -20 %/+50 % of the 30 GPa target.
  for (const TestResult* r : {&c, &t}) {
    EXPECT_GT(r->young_modulus, 24e9);
    EXPECT_LT(r->young_modulus, 45e9);
    EXPECT_GT(r->poisson_ratio, 0.12);
    EXPECT_LT(r->poisson_ratio, 0.32);
    // The platen gap and the interior fit measure the same axial strain in the elastic range.
    EXPECT_NEAR(r->young_modulus_platen / r->young_modulus, 1.0, 0.15);
  }
  // The same elastic assembly loaded either way: the two moduli agree.
  EXPECT_NEAR(t.young_modulus / c.young_modulus, 1.0, 0.1);
}

}  // namespace
}  // namespace cdem
