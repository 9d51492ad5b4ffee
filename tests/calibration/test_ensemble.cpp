// The mean of an ensemble of virtual tests (calibration/ensemble.hpp): the mean and sample standard
// deviation of each quantity, optional quantities only when every member has them, the stop reason
// a stage must see, and the seeds of an ensemble.
#include <gtest/gtest.h>

#include <cmath>

#include "calibration/ensemble.hpp"

namespace cdem {
namespace {

Measured member(double e, double fc, std::optional<double> d05, StopReason stop = StopReason::post_peak) {
  Measured m;
  m.young_modulus = e;
  m.poisson_ratio = 0.2;
  m.peak_stress = fc;
  m.peak_strain = 2e-3;
  m.ductility_D05 = d05;
  m.fracture_energy = 100;
  m.steps = 1000;
  m.stop_reason = stop;
  return m;
}

TEST(Ensemble, MeanAndSampleStandardDeviationOfEachQuantity) {
  const Measured m = ensemble_mean({member(29e9, 60e6, 1e-3), member(30e9, 66e6, 2e-3), member(31e9, 72e6, 3e-3)});
  EXPECT_DOUBLE_EQ(m.young_modulus, 30e9);
  EXPECT_DOUBLE_EQ(m.peak_stress, 66e6);
  ASSERT_TRUE(m.ductility_D05 && m.fracture_energy);
  EXPECT_NEAR(*m.ductility_D05, 2e-3, 1e-18);
  ASSERT_TRUE(m.spread);
  EXPECT_NEAR(m.spread->young_modulus, 1e9, 1e-6);  // sqrt(((-1)^2 + 0 + 1^2) / (3 - 1)) GPa
  EXPECT_NEAR(m.spread->peak_stress, 6e6, 1e-8);
  EXPECT_NEAR(*m.spread->ductility_D05, 1e-3, 1e-18);
  EXPECT_NEAR(m.spread->poisson_ratio, 0.0, 1e-15);  // the same in every member (the mean rounds)
  EXPECT_NEAR(*m.spread->fracture_energy, 0.0, 1e-12);
  EXPECT_EQ(m.members, 3);
  EXPECT_EQ(m.steps, 3000u);
}

TEST(Ensemble, OneMemberIsItselfWithNoSpread) {
  const Measured one = member(30e9, 66e6, 1e-3);
  const Measured m = ensemble_mean({one});
  EXPECT_EQ(m.young_modulus, one.young_modulus);
  EXPECT_EQ(m.members, 1);
  EXPECT_FALSE(m.spread);
  EXPECT_THROW(ensemble_mean({}), std::invalid_argument);
}

TEST(Ensemble, AQuantityMissingInOneMemberHasNoMean) {
  // A compression that stopped before D0.5 on one seed: the ensemble has no D0.5, and says why.
  const Measured m =
      ensemble_mean({member(30e9, 66e6, 1e-3), member(30e9, 66e6, std::nullopt, StopReason::max_strain), member(30e9, 66e6, 1e-3)});
  EXPECT_FALSE(m.ductility_D05);
  EXPECT_FALSE(m.spread->ductility_D05);
  EXPECT_EQ(m.stop_reason, StopReason::max_strain);
  EXPECT_EQ(ensemble_mean({member(30e9, 66e6, 1e-3), member(30e9, 66e6, 1e-3)}).stop_reason, StopReason::post_peak);
}

TEST(Ensemble, QuasiStaticOnlyWhenEveryMemberIs) {
  Measured slow = member(30e9, 66e6, 1e-3), fast = slow;
  fast.quasi_static = false;
  EXPECT_TRUE(ensemble_mean({slow, slow}).quasi_static);
  EXPECT_FALSE(ensemble_mean({slow, fast}).quasi_static);
}

TEST(Ensemble, SeedsFollowTheCaseSeed) {
  EXPECT_EQ(ensemble_seeds(7, 3), (std::vector<std::uint64_t>{7, 8, 9}));
  EXPECT_EQ(ensemble_seeds(1, 1), (std::vector<std::uint64_t>{1}));
}

}  // namespace
}  // namespace cdem
