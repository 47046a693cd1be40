// The distance follower's multi-step speed with hysteresis (3.2.1; the design is in
// docs/controllers.md): the level rises only above the band around d_target and falls only at
// d_target, so it holds inside the band.
#include "control/distance_follower.hpp"

#include <gtest/gtest.h>

namespace formsim {
namespace {

HysteresisSpeed controller() {
  HysteresisSpeed h;
  h.d_target = 2.0;
  h.leader_margin = 0.125;  // band [1.875, 2.125]
  h.far_margin = 0.5;       // level 2 beyond 2.5 m
  h.bonus = 0.125;
  h.huge_bonus = 0.25;
  return h;
}

TEST(HysteresisSpeed, RisesAboveTheBandHoldsInsideFallsAtTarget) {
  HysteresisSpeed h = controller();
  EXPECT_EQ(h.update(2.1), 0.0);    // inside the band from level 0: stays 0
  EXPECT_EQ(h.update(2.2), 0.125);  // above the band: level 1
  EXPECT_EQ(h.level, 1);
  EXPECT_EQ(h.update(2.1), 0.125);  // back inside the band: the level holds (hysteresis)
  EXPECT_EQ(h.update(2.01), 0.125);
  EXPECT_EQ(h.update(2.0), 0.0);  // down to d_target: level 0
  EXPECT_EQ(h.level, 0);
  EXPECT_EQ(h.update(2.6), 0.25);    // beyond far_margin: level 2
  EXPECT_EQ(h.update(2.3), 0.25);    // above the band but not far: the level does not drop to 1
  EXPECT_EQ(h.update(2.125), 0.25);  // the band edge belongs to the band
  EXPECT_EQ(h.update(1.9), 0.0);
}

TEST(HysteresisSpeed, NeverSlowsBelowTheBaseSpeed) {
  HysteresisSpeed h = controller();
  // Too near the leader: no negative bonus; Algorithm 1's release flag stops the robot instead.
  EXPECT_EQ(h.update(1.0), 0.0);
  EXPECT_EQ(h.level, 0);
  EXPECT_EQ(h.update(2.2), 0.125);
  EXPECT_EQ(h.update(1.0), 0.0);
}

TEST(HysteresisSpeed, AFarStartCatchesUpAtTheHugeBonusUntilTarget) {
  // The thesis's far start (Figure 3.4b): the follower has fallen back to 2.9 m and closes the
  // gap; the bonus stays huge all the way down to d_target, never the small one on the way.
  HysteresisSpeed h = controller();
  for (int cm = 290; cm > 200; cm -= 10) EXPECT_EQ(h.update(cm / 100.0), 0.25) << cm;
  EXPECT_EQ(h.update(2.0), 0.0);
  EXPECT_EQ(h.update(2.1), 0.0);  // and it stays at the base speed inside the band
}

}  // namespace
}  // namespace formsim
