// A NaN in the state stops the run at the step it shows in, naming where it is: the first link
// whose force it reached (else the particle).
#include <gtest/gtest.h>

#include <cmath>
#include <string>

#include "core/error.hpp"
#include "support/crushed_prism.hpp"

namespace cdem {
namespace {

std::string step_error(Simulation& sim) {
  try {
    sim.step();
  } catch (const RunError& e) {
    return e.what();
  }
  return "";
}

// The laws read the velocities too: the NaN is in 11's links before the integration sees it.
TEST(NonFinite, AVelocityNaNNamesALinkOfTheParticle) {
  Simulation sim = testing::crushed_prism();
  sim.run(5);
  sim.particles().velocity[11].y = std::nan("");
  const std::string message = step_error(sim);
  EXPECT_NE(message.find("became NaN or infinite at step 5"), std::string::npos) << message;
  EXPECT_NE(message.find(" in the link between particles "), std::string::npos) << message;
  EXPECT_NE(message.find("11"), std::string::npos) << message;
  EXPECT_NE(message.find("solver.time_step_safety"), std::string::npos) << message;
}

TEST(NonFinite, APositionNaNNamesTheLinkItReachesFirst) {
  Simulation sim = testing::crushed_prism();
  sim.run(5);
  sim.particles().position[11].x = std::nan("");  // the next force evaluation spreads it to 11's links
  const std::string message = step_error(sim);
  EXPECT_NE(message.find(" in the link between particles "), std::string::npos) << message;
  EXPECT_NE(message.find("11"), std::string::npos) << message;
}

}  // namespace
}  // namespace cdem
