// Issue 10, Algorithm 2 behind the leader: the thesis's "too far => slower" assumes a follower
// ahead of its leader. With speed_rule: along_track the signed along-track error to the formation
// point sets the speed, and every quadrant of O = (+-1, +-1) reaches formation. Each follower
// starts on its formation point of the leader's start (the shipped start suits O = (1, 1) only).
// The offset follower is chaotic (a 1e-5 m change of the start moves its trajectory by
// decimetres), so each claim is judged over an ensemble of starts perturbed by up to 0.8 mm.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <iomanip>
#include <sstream>
#include <string>
#include <vector>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;

struct Ensemble {
  double time_in_formation_mean = 0.0;
  double formation_error_worst = 0.0;  // the largest formation_error_mean_steady over the starts
  int reached = 0;                     // runs whose follower entered the band
};

constexpr int kStarts = 6;

std::string number(double v) {
  std::ostringstream o;
  o << std::setprecision(17) << v;
  return o.str();
}

Ensemble run(const std::string& rule, double along, double left) {
  Ensemble e;
  Pose2 leader;
  for (const RobotSpec& r : loadShipped("eight_offset").robots)
    if (r.name == "leader") leader = r.start;
  const Vec2 at = leader.position() + rotate(Vec2(along, left), leader.theta);
  for (int k = 0; k < kStarts; ++k) {
    ScenarioSpec spec = loadShipped(
        "eight_offset",
        {"robots.follower.controller.speed_rule=" + rule,
         "robots.follower.controller.offset=[" + number(along) + ", " + number(left) + "]",
         "robots.follower.start=[" + number(at.x() + 1e-4 * k) + ", " +
             number(at.y() - 1.3e-4 * k) + ", " + number(leader.theta) + "]"});
    spec.record_every = 50;
    const RunResult res = runScenario(spec, builtinControllers());
    const double tif = metric(res, "follower", "time_in_formation");
    e.time_in_formation_mean += tif / kStarts;
    e.reached += std::isfinite(metric(res, "follower", "time_to_formation")) && tif > 0.0;
    e.formation_error_worst =
        std::max(e.formation_error_worst, metric(res, "follower", "formation_error_mean"));
  }
  return e;
}

TEST(SpeedRule, AlongTrackReachesFormationInAllFourQuadrants) {
  for (double along : {1.0, -1.0})
    for (double left : {1.0, -1.0}) {
      const Ensemble e = run("along_track", along, left);
      const std::string o = "O = (" + std::to_string(along) + ", " + std::to_string(left) + ")";
      // Ahead of the leader both rules give 0.23-0.33 of the run in the band.
      EXPECT_EQ(e.reached, kStarts) << o;
      EXPECT_GT(e.time_in_formation_mean, 0.2) << o;
      // The shipped O = (1, 1) case averages 0.55 m; behind the leader the thesis rule drifts off.
      EXPECT_LT(e.formation_error_worst, 0.7) << o;
      RecordProperty("tif_" + std::to_string(int(along)) + "_" + std::to_string(int(left)),
                     std::to_string(e.time_in_formation_mean));
    }
}

TEST(SpeedRule, TheThesisRuleRarelyHoldsFormationBehindTheLeader) {
  // The defect along_track fixes, so the test above cannot pass for a reason of its own: behind
  // the leader "too far => slower" lets it drop back (under 0.1 of the run in the band, against
  // about 0.3 with along_track from the same starts).
  for (double left : {1.0, -1.0}) {
    const Ensemble thesis = run("thesis", -1.0, left);
    const Ensemble along = run("along_track", -1.0, left);
    EXPECT_LT(thesis.time_in_formation_mean, 0.15) << left;
    EXPECT_GT(along.time_in_formation_mean, thesis.time_in_formation_mean + 0.1) << left;
  }
}

}  // namespace
}  // namespace formsim
