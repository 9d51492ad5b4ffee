// drive_law: the rows are streamed one per increment, and a force that overflows stops the drive
// naming the step and segment instead of writing nan.
#include "lab/law_driver.hpp"

#include <gtest/gtest.h>

#include "core/error.hpp"

namespace cdem {
namespace {

LawCase stretch(double young_modulus, double travel, int steps) {
  LawCase law;
  law.material.young_modulus = young_modulus;
  law.path.push_back({Vec3{travel, 0, 0}, Vec3{}, Vec3{}, steps});
  return law;
}

TEST(LawDriver, StreamsOneRowPerIncrementAfterTheRestingPair) {
  long rows = 0, last_step = -1;
  drive_law(stretch(30e9, 1e-6, 500), [&](const LawRow& r) {
    EXPECT_EQ(r.step, last_step + 1);
    last_step = r.step;
    ++rows;
  });
  EXPECT_EQ(rows, 501);
  EXPECT_EQ(drive_law(stretch(30e9, 1e-6, 500)).size(), 501u);
  EXPECT_EQ(law_csv(drive_law(stretch(30e9, 1e-6, 3))).substr(0, law_csv_header().size()), law_csv_header());
}

TEST(LawDriver, AnOverflowingForceStopsNamingTheStep) {
  // Compression by a tenth of the radii at a modulus no case file accepts: Kn * u overflows.
  LawCase law = stretch(1e308, -1e-3, 4);
  law.link = LawLink::contact;
  try {
    drive_law(law, [](const LawRow&) {});
    FAIL() << "expected a RunError";
  } catch (const RunError& e) {
    const std::string what = e.what();
    EXPECT_NE(what.find("law: at step 1 (path segment 0)"), std::string::npos) << what;
    EXPECT_NE(what.find("not finite"), std::string::npos) << what;
  }
}

}  // namespace
}  // namespace cdem
