// The offset follower's pure parts: Algorithm 2's speed rule as the reading notes restore it
// (branch by branch, in order) and the point filter of 3.3.2, against hand-computed values.
#include "control/offset_follower.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

namespace formsim {
namespace {

// Margins with exact binary values, so the band edges d_target +- leader_margin are exact.
OffsetSpeedParams params() {
  OffsetSpeedParams p;
  p.base = 0.25;
  p.safety_margin = 0.5;
  p.head_margin = 0.375;
  p.leader_margin = 0.125;
  p.bonus = 0.125;
  p.huge_bonus = 0.25;
  p.d_target = 1.5;  // |O|
  return p;
}

double speed(const OffsetSpeedParams& p, double to_leader, double to_end, bool* waiting) {
  *waiting = true;  // every branch must set it
  return offsetFollowerSpeed(p, to_leader, to_end, waiting);
}

TEST(OffsetFollowerSpeed, EachBranchOfAlgorithm2) {
  const OffsetSpeedParams p = params();
  bool waiting = false;
  // 1: nearer than safetyMargin: stop and wait, whatever else holds.
  EXPECT_EQ(speed(p, 0.4, 5.0, &waiting), 0.0);
  EXPECT_TRUE(waiting);
  // 2: more than headMargin from the end of its own path: base + hugeBonus.
  EXPECT_EQ(speed(p, 1.5, 0.5, &waiting), 0.5);
  EXPECT_FALSE(waiting);
  // 3: farther from the leader than d_target + leaderMargin (1.625): base - bonus.
  EXPECT_EQ(speed(p, 1.7, 0.1, &waiting), 0.125);
  EXPECT_FALSE(waiting);
  // 4: inside the band |d - d_target| <= leaderMargin: base.
  EXPECT_EQ(speed(p, 1.45, 0.1, &waiting), 0.25);
  EXPECT_EQ(speed(p, 1.625, 0.1, &waiting), 0.25);  // the edges belong to the band
  EXPECT_EQ(speed(p, 1.375, 0.1, &waiting), 0.25);
  // 5: nearer than d_target - leaderMargin (1.375) but outside the safety margin: base + bonus.
  EXPECT_EQ(speed(p, 0.9, 0.1, &waiting), 0.375);
  EXPECT_FALSE(waiting);
  // 6: otherwise (only an undefined distance reaches it): stop, without waiting.
  EXPECT_EQ(speed(p, std::numeric_limits<double>::quiet_NaN(), 0.1, &waiting), 0.0);
  EXPECT_FALSE(waiting);
}

TEST(OffsetFollowerSpeed, BranchesAreTriedInOrder) {
  const OffsetSpeedParams p = params();
  bool waiting = false;
  // Far behind its formation point beats "too far from the leader" (2 before 3).
  EXPECT_EQ(speed(p, 3.0, 1.0, &waiting), 0.5);
  // The safety rule beats the boost (1 before 2).
  EXPECT_EQ(speed(p, 0.49, 1.0, &waiting), 0.0);
  EXPECT_TRUE(waiting);
  // At exactly safetyMargin the robot may drive (the rule is a strict <).
  EXPECT_EQ(speed(p, 0.5, 0.1, &waiting), 0.375);
  EXPECT_FALSE(waiting);
}

TEST(OffsetFollowerSpeed, ASafetyMarginOfZeroSwitchesTheRuleOff) {
  OffsetSpeedParams p = params();
  p.safety_margin = 0.0;  // safety=false: the follower drives on into its leader (3.3.2)
  bool waiting = true;
  EXPECT_EQ(speed(p, 0.05, 0.1, &waiting), 0.375);
  EXPECT_FALSE(waiting);
}

TEST(AlongTrackError, SignedAlongTheLeadersHeadingInEveryQuadrant) {
  // Leader at (1, 2) heading +y: O = [along, left] = (1, 1) puts the point at (0, 3).
  const Pose2 leader{1.0, 2.0, M_PI / 2};
  EXPECT_NEAR(alongTrackError(leader, {1.0, 1.0}, {0.0, 3.0}), 0.0, 1e-12);
  EXPECT_NEAR(alongTrackError(leader, {1.0, 1.0}, {0.0, 2.5}), 0.5, 1e-12);    // behind it
  EXPECT_NEAR(alongTrackError(leader, {-1.0, 1.0}, {0.0, 1.5}), -0.5, 1e-12);  // ahead of it
  EXPECT_NEAR(alongTrackError(leader, {-1.0, -1.0}, {5.0, 0.5}), 0.5, 1e-12);  // lateral ignored
}

TEST(OffsetFollowerSpeedAlongTrack, BehindIsFasterAheadSlowerWhicheverSideTheLeaderIs) {
  const OffsetSpeedParams p = params();
  bool waiting = true;
  // 1 and 2 as in the thesis.
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 0.4, 5.0, 1.0, &waiting), 0.0);
  EXPECT_TRUE(waiting);
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 1.5, 0.5, -1.0, &waiting), 0.5);
  EXPECT_FALSE(waiting);
  // Behind the formation point by more than leaderMargin: base + bonus, even though the leader
  // is far (the thesis's rule 3 would slow it: the follower behind its leader never catches up).
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 2.0, 0.25, 0.25, &waiting), 0.375);
  EXPECT_EQ(offsetFollowerSpeed(p, 2.0, 0.25, &waiting), 0.125);
  // Ahead of it: base - bonus; within the band: base.
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 2.0, 0.25, -0.25, &waiting), 0.125);
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 2.0, 0.25, 0.125, &waiting), 0.25);
  EXPECT_EQ(offsetFollowerSpeedAlongTrack(p, 2.0, 0.25, -0.125, &waiting), 0.25);
}

TEST(PointFilter, LastStepRejectsAJumpAndBreaksAfterAGap) {
  PointFilter f(PointFilter::Mode::kLastStep, 3.0);
  EXPECT_TRUE(f.accept({0, 0}, 1));
  EXPECT_TRUE(f.accept({1, 0}, 1));  // no step to compare with yet
  EXPECT_TRUE(f.accept({2, 0}, 1));
  EXPECT_TRUE(f.accept({4.9, 0}, 1));   // 2.9 <= 3 x 1
  EXPECT_TRUE(f.accept({5.9, 0}, 1));   // the last step is now 1 again
  EXPECT_FALSE(f.accept({9.2, 0}, 1));  // 3.3 > 3 x 1
  EXPECT_EQ(f.rejected(), 1u);
  // After a gap of three lost points every later point is measured from the point before the
  // gap, so the filter never recovers (the thesis's observation).
  EXPECT_FALSE(f.accept({9.9, 0}, 4));
  EXPECT_FALSE(f.accept({10.9, 0}, 5));
  EXPECT_FALSE(f.accept({11.9, 0}, 6));
  EXPECT_EQ(f.rejected(), 4u);
}

TEST(PointFilter, GlobalAverageAllowsOneStepPerLostPoint) {
  PointFilter f(PointFilter::Mode::kGlobalAverage, 3.0);
  EXPECT_TRUE(f.accept({0, 0}, 1));
  EXPECT_TRUE(f.accept({1, 0}, 1));
  EXPECT_TRUE(f.accept({2, 0}, 1));     // average step 1 m
  EXPECT_FALSE(f.accept({5.5, 0}, 1));  // 3.5 > 3 x 1 x 1
  // The same point after two lost messages spans 3 leader points: 3.5 <= 3 x 1 x 3.
  EXPECT_TRUE(f.accept({5.5, 0}, 3));
  // The average (per leader point) is now (1 + 1 + 3.5 / 3) / 3 = 19/18 m.
  EXPECT_FALSE(f.accept({5.5 + 3.0 * 19.0 / 18.0 + 1e-9, 0}, 1));
  EXPECT_TRUE(f.accept({5.5 + 3.0 * 19.0 / 18.0 - 1e-9, 0}, 1));
  EXPECT_EQ(f.rejected(), 2u);
}

TEST(PointFilter, OffAcceptsEverything) {
  PointFilter f(PointFilter::Mode::kOff, 3.0);
  EXPECT_TRUE(f.accept({0, 0}, 1));
  EXPECT_TRUE(f.accept({1, 0}, 1));
  EXPECT_TRUE(f.accept({100, 0}, 1));
  EXPECT_EQ(f.rejected(), 0u);
}

}  // namespace
}  // namespace formsim
