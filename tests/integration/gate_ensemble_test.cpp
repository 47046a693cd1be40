// Issue 26's targets for localizing before acting, checked in the loop over 20 seeds each on
// the generated offices (scenarios/maps/make_office_map.py): global localization from a
// uniform belief, and a kidnapping to a far pose. Ensembles, never one trajectory: AMCL is
// chaotic. Labelled slow (tests/integration/CMakeLists.txt): Release runs it, ASan does not.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;

constexpr int kSeeds = 20;

// The success: the path completed and the final estimate within 0.2 m and 0.1 rad.
bool succeeded(const RunResult& r) {
  const RobotResult& robot = r.robots.at(0);
  return robot.number_attrs.count("finish_time") == 1 &&
         metric(r, robot.name, "localization_error_final") <= 0.2 &&
         metric(r, robot.name, "heading_error_final") <= 0.1;
}

// Success over the seeds; in every seed no contact at all while the robot was not localized.
int successes(const std::string& scenario, const std::vector<std::string>& sets) {
  int ok = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    std::vector<std::string> s = sets;
    s.push_back("seed=" + std::to_string(seed));
    const ScenarioSpec spec = loadShipped(scenario, s);
    const RunResult r = runScenario(spec, builtinControllers());
    EXPECT_EQ(metric(r, "solo", "contacts_unlocalized"), 0.0) << scenario << " seed " << seed;
    ok += succeeded(r);
  }
  return ok;
}

// The robot turns in place until its estimate is trusted (until_localized: rotate, as the
// office scenarios ship), then drives the route. Acting from the first tick instead succeeds
// in 10 and 2 of these 20 seeds (`--set robots.solo.localization=amcl`, docs/localization.md).
TEST(OfficeGlobalLocalization, InTheLoopAtLeastNinetyPercentOfSeedsEndWhereThePathEnds) {
  for (const char* scenario : {"office20_global", "office50_global"}) {
    const int ok = successes(scenario, {});
    std::printf("%s: %d of %d seeds succeed in the loop\n", scenario, ok, kSeeds);
    EXPECT_GE(ok, 18) << scenario;
  }
}

// Halfway along the 15 m corridor of office50's route the robot is carried 6 m back along it
// and turned 2.5 rad, its odometry none the wiser. The gate must see it (AMCL's recovery signal,
// or the estimate jumping to another mode) and hold the robot turning in place until it trusts
// its estimate again, touching nothing meanwhile. A corridor is the hard case: poses a few
// metres apart along it look alike, so AMCL can settle on one of them and the robot drive on it
// into a wall until the next jump; held there, it backs out the way it came and stands rather
// than turn into the wall. Measured when written: detected in 20 of 20 seeds, the route ended in
// 13, no contact while relocalizing in 20.
TEST(OfficeKidnapping, AFarKidnappingIsDetectedAndTheRouteStillEnds) {
  int ok = 0, detected = 0, clean = 0;
  for (int seed = 1; seed <= kSeeds; ++seed) {
    // From the true start pose: the kidnapping, not the start, is under test.
    const ScenarioSpec spec =
        loadShipped("office50_global",
                    {"seed=" + std::to_string(seed), "robots.solo.amcl.global_localization=false"});
    Simulation sim(spec, builtinControllers());
    bool kidnapped = false;
    while (!sim.done()) {
      const Pose2 p = sim.truePose(0);
      if (!kidnapped && p.x < 27.0 && std::abs(p.y - 18.95) < 0.8) {
        sim.teleport(0, {33.0, 18.88, p.theta + 2.5});
        kidnapped = true;
      }
      sim.step();
    }
    const RunResult r = sim.takeResult();
    ASSERT_TRUE(kidnapped) << "seed " << seed << ": the robot never reached the corridor";
    detected += metric(r, "solo", "kidnaps_detected") >= 1.0;
    ok += succeeded(r);
    clean += metric(r, "solo", "contacts_unlocalized") == 0.0;
    std::printf(
        "seed %2d: kidnaps detected %.0f, relocalized after %.2f s, final error %.3f m, "
        "%.0f contacts while not localized\n",
        seed, metric(r, "solo", "kidnaps_detected"), metric(r, "solo", "time_to_relocalize"),
        metric(r, "solo", "localization_error_final"), metric(r, "solo", "contacts_unlocalized"));
  }
  std::printf("kidnapping: detected in %d, success in %d, no contact while lost in %d of %d\n",
              detected, ok, clean, kSeeds);
  EXPECT_GE(detected, 19);
  EXPECT_GE(ok, 10);
  EXPECT_GE(clean, kSeeds - 1);
}

}  // namespace
}  // namespace formsim
