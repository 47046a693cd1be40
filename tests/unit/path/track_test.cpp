// Distances along a track, thesis (3.1)-(3.4), and the offset point of 3.3.1 with (3.6),
// against values computed by hand on small tracks.
#include "path/track.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>

namespace formsim {
namespace {

// An open square: (0,0) -> (3,0) -> (3,4) -> (0,4); arc lengths 0, 3, 7, 10.
const Path kTrack({{0, 0}, {3, 0}, {3, 4}, {0, 4}});

TEST(TrackDistance, SumsTheThreeTermsOf34) {
  // Follower at (1,0) heading for point i = 1; the leader at (2,4) has passed j - 1 = 2.
  // (3.3) |(3,0) - (1,0)| = 2, (3.1) s_2 - s_1 = 7 - 3 = 4, (3.2) |(2,4) - (3,4)| = 1.
  EXPECT_DOUBLE_EQ(trackDistance(kTrack, {1, 0}, 1, {2, 4}, 2), 7.0);
  // Both on the track, d is the difference of their arc lengths: s_L = 8, s_F = 1.
  EXPECT_DOUBLE_EQ(trackDistance(kTrack, {1, 0}, 1, {2, 4}, 2), 8.0 - 1.0);
}

TEST(TrackDistance, OffTrackFollowerCountsItsStraightLineToTheTarget) {
  // The follower 1 m beside the track: (3.3) is Euclidean, sqrt(2^2 + 1^2).
  EXPECT_DOUBLE_EQ(trackDistance(kTrack, {1, -1}, 1, {3, 1}, 1), std::sqrt(5.0) + 0.0 + 1.0);
}

TEST(TrackDistance, SameSegmentAndFollowerAheadOfTheLastPassedPoint) {
  // Target point = the leader's last passed point: the middle term (3.1) vanishes.
  EXPECT_DOUBLE_EQ(trackDistance(kTrack, {3, 1}, 2, {1, 4}, 2), 3.0 + 0.0 + 2.0);
  // The follower's target (i = 2) lies beyond j - 1 = 1: (3.1) is s_1 - s_2 = -4, so d is still
  // the lead along the track: leader at s = 5, follower at s = 4.
  EXPECT_DOUBLE_EQ(trackDistance(kTrack, {3, 1}, 2, {3, 2}, 1), 1.0);
}

TEST(TrackDistance, DistanceToTheEndOfTheTrack) {
  // To point 1 (2 m), then s_3 - s_1 = 7 m of track.
  EXPECT_DOUBLE_EQ(distanceToTrackEnd(kTrack, {1, 0}, 1), 9.0);
  EXPECT_DOUBLE_EQ(distanceToTrackEnd(kTrack, {0, 5}, 3), 1.0);
  EXPECT_DOUBLE_EQ(distanceToTrackEnd(kTrack, {0, 5}, 4), 0.0);  // past the last point
}

TEST(OffsetPoint, RotatesTheOffsetByTheLeadersHeading36) {
  const Vec2 o(1.0, 1.0);  // 1 m ahead, 1 m to the left of the leader's direction of travel
  Vec2 q;
  // Heading east (theta = 0): O unrotated (Figure 3.7, left).
  ASSERT_TRUE(offsetPoint({0, 0}, {1, 0}, o, &q));
  EXPECT_NEAR(q.x(), 2.0, 1e-15);
  EXPECT_NEAR(q.y(), 1.0, 1e-15);
  // Heading north: O rotated by 90 degrees is (-1, 1).
  ASSERT_TRUE(offsetPoint({0, 0}, {0, 2}, o, &q));
  EXPECT_NEAR(q.x(), -1.0, 1e-15);
  EXPECT_NEAR(q.y(), 3.0, 1e-15);
  // Heading west: (3.6) is atan2 (theta = pi), not atan (which would give 0 and the east side).
  ASSERT_TRUE(offsetPoint({1, 0}, {0, 0}, o, &q));
  EXPECT_NEAR(q.x(), -1.0, 1e-15);
  EXPECT_NEAR(q.y(), -1.0, 1e-15);
  // Heading north-east, O = (1, 0): 1 m along the diagonal.
  ASSERT_TRUE(offsetPoint({0, 0}, {1, 1}, {1, 0}, &q));
  EXPECT_NEAR(q.x(), 1.0 + std::numbers::sqrt2 / 2, 1e-15);
  EXPECT_NEAR(q.y(), 1.0 + std::numbers::sqrt2 / 2, 1e-15);
}

TEST(OffsetPoint, KeepsTheOffsetsLengthAndIgnoresTheStepLength) {
  const Vec2 o(1.0, 1.0);
  Vec2 short_step, long_step;
  ASSERT_TRUE(offsetPoint({0, 0}, {0.1, 0}, o, &short_step));  // step 3: the difference is normed
  ASSERT_TRUE(offsetPoint({-4.9, 0}, {0.1, 0}, o, &long_step));
  EXPECT_NEAR((short_step - long_step).norm(), 0.0, 1e-15);
  for (double a = -3.0; a <= 3.0; a += 0.25) {
    const Vec2 p(std::cos(a), std::sin(a));
    ASSERT_TRUE(offsetPoint({0, 0}, p, o, &short_step));
    EXPECT_NEAR((short_step - p).norm(), std::numbers::sqrt2, 1e-12) << a;
    // The angle between the leader's direction and the offset stays 45 degrees (Figure 3.7).
    EXPECT_NEAR(p.dot(short_step - p) / std::numbers::sqrt2, std::cos(std::numbers::pi / 4), 1e-12);
  }
}

TEST(OffsetPoint, TwoEqualPointsGiveNoDirection) {
  Vec2 q(7, 7);
  EXPECT_FALSE(offsetPoint({1, 2}, {1, 2}, {1, 1}, &q));
  EXPECT_EQ(q, Vec2(7, 7));  // left untouched
}

}  // namespace
}  // namespace formsim
