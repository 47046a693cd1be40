// Ordering the leader's path points by its index (control/point_order.hpp): where a point goes,
// and that both followers build from points in any arrival order the track in-order delivery
// builds, unless a late point's place is already behind them.
#include "control/point_order.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <vector>

#include "control/distance_follower.hpp"
#include "control/offset_follower.hpp"

namespace formsim {
namespace {

ReceivedPoints received(std::initializer_list<std::pair<std::size_t, std::size_t>> index_size) {
  ReceivedPoints r;
  for (const auto& [i, n] : index_size) r[i] = {Vec2::Zero(), n};
  return r;
}

TEST(PlacePathPoint, NewerAppendsRepeatIsIgnoredLateInsertsAfterItsPredecessor) {
  EXPECT_EQ(placePathPoint({}, 5, 1, 0).place, PointPlace::kAppend);
  const ReceivedPoints r = received({{1, 2}, {2, 3}, {5, 4}});
  EXPECT_EQ(placePathPoint(r, 6, 1, 0).place, PointPlace::kAppend);
  EXPECT_EQ(placePathPoint(r, 9, 1, 3).place, PointPlace::kAppend);  // a gap: appended as before
  EXPECT_EQ(placePathPoint(r, 2, 1, 0).place, PointPlace::kDuplicate);
  EXPECT_EQ(placePathPoint(r, 5, 1, 3).place, PointPlace::kDuplicate);
  // 3 and 4 belong between 2 and 5: the track keeps what it had after 2 (3 points).
  Placement pl = placePathPoint(r, 4, 1, 0);
  EXPECT_EQ(pl.place, PointPlace::kInsert);
  ASSERT_TRUE(pl.after.has_value());
  EXPECT_EQ(*pl.after, 2u);
  EXPECT_EQ(pl.keep, 3u);
  // Before every received point: the track keeps only its initial part.
  pl = placePathPoint(r, 0, 1, 0);
  EXPECT_EQ(pl.place, PointPlace::kInsert);
  EXPECT_FALSE(pl.after.has_value());
  EXPECT_EQ(pl.keep, 1u);
}

TEST(PlacePathPoint, LateIsStaleOnceTheFollowerPassedAPointAfterItsPlace) {
  const ReceivedPoints r = received({{1, 2}, {2, 3}, {5, 4}});
  // passed = 2 is the last point kept (the one after 2): the segment beyond is still ahead.
  EXPECT_EQ(placePathPoint(r, 3, 1, 2).place, PointPlace::kInsert);
  EXPECT_EQ(placePathPoint(r, 3, 1, 3).place, PointPlace::kStale);
  EXPECT_EQ(placePathPoint(r, 0, 1, 0).place, PointPlace::kInsert);
  EXPECT_EQ(placePathPoint(r, 0, 1, 1).place, PointPlace::kStale);
}

// A leader track with turns, so a point folded in the wrong order changes the follower's track.
std::vector<Vec2> leaderTrack() {
  std::vector<Vec2> pts;
  for (int k = 0; k < 12; ++k) pts.emplace_back(0.5 * k, 0.4 * std::sin(0.7 * k));
  return pts;
}

ControllerContext context() {
  ControllerContext c;
  c.robot = "follower";
  c.leader = "leader";
  c.period = 0.01;
  c.limits = {1.0, 4.0};
  return c;
}

std::unique_ptr<FollowerBase> makeFollower(bool offset, double max_segment) {
  if (offset) {
    OffsetFollowerParams p;
    p.follower.max_segment = max_segment;
    p.point_filter = "last_step";  // stateful: a rebuild must restore it too
    auto f = std::make_unique<OffsetFollower>();
    f->configure(OffsetFollowerParams::schema().params(p), context());
    return f;
  }
  DistanceFollowerParams p;
  p.follower.max_segment = max_segment;
  auto f = std::make_unique<DistanceFollower>();
  f->configure(DistanceFollowerParams::schema().params(p), context());
  return f;
}

// Delivers leader points `order` (indices into leaderTrack(), repeats allowed) one control step
// each, with the follower standing at `at` (behind the track: nothing is passed).
std::vector<Vec2> trackFrom(FollowerBase& f, const std::vector<std::size_t>& order,
                            const Vec2& at = Vec2(-3.0, 0.0)) {
  const std::vector<Vec2> pts = leaderTrack();
  const Pose2 pose{at.x(), at.y(), 0.0};
  f.reset(pose);
  std::uint64_t tick = 0;
  for (std::size_t i : order) {
    const std::vector<Message> inbox = {
        {kTopicPath, "leader", tick, tick, {pts[i].x(), pts[i].y(), static_cast<double>(i)}}};
    ControlOutput out;
    f.compute({tick, 0.01 * static_cast<double>(tick), pose, inbox}, out);
    ++tick;
  }
  return f.track().points();
}

TEST(FollowerPointOrder, AnyArrivalOrderBuildsTheInOrderTrack) {
  const std::vector<std::size_t> in_order = {0, 1, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11};
  const std::vector<std::vector<std::size_t>> arrivals = {
      {1, 0, 2, 3, 4, 5, 6, 7, 8, 9, 10, 11},           // the first two swapped (one tick)
      {0, 2, 1, 3, 5, 4, 6, 8, 7, 9, 11, 10},           // pairs swapped along the way
      {3, 1, 0, 2, 7, 6, 4, 5, 11, 9, 8, 10},           // late by several points
      {0, 1, 1, 2, 0, 3, 4, 4, 5, 6, 7, 8, 9, 10, 11},  // repeats
  };
  for (bool offset : {false, true})
    for (double max_segment : {0.0, 0.2}) {
      const auto reference = makeFollower(offset, max_segment);
      const std::vector<Vec2> want = trackFrom(*reference, in_order);
      ASSERT_GT(want.size(), 8u);
      for (const auto& order : arrivals) {
        const auto f = makeFollower(offset, max_segment);
        EXPECT_EQ(trackFrom(*f, order), want)
            << (offset ? "offset" : "distance") << " max_segment " << max_segment;
        EXPECT_EQ(f->stalePoints(), 0u);
      }
    }
}

TEST(FollowerPointOrder, ALostPointIsSpannedAsBeforeAndArrivingLaterFillsItsPlace) {
  for (bool offset : {false, true}) {
    const auto in_order = makeFollower(offset, 0.0);
    const std::vector<Vec2> without_5 = trackFrom(*in_order, {0, 1, 2, 3, 4, 6, 7, 8});
    const auto lost = makeFollower(offset, 0.0);
    EXPECT_EQ(trackFrom(*lost, {0, 1, 2, 3, 4, 6, 7, 8}), without_5);
    const auto late = makeFollower(offset, 0.0);
    const auto full = makeFollower(offset, 0.0);
    EXPECT_EQ(trackFrom(*late, {0, 1, 2, 3, 4, 6, 7, 8, 5}),
              trackFrom(*full, {0, 1, 2, 3, 4, 5, 6, 7, 8}));
  }
}

TEST(FollowerPointOrder, ALatePointBehindTheFollowerIsDroppedAsStale) {
  // The distance follower's track is the leader's points: standing at x = 1.2 it has passed the
  // points at x = 0, 0.5 and 1.0 (indices 0..2 of its track after the start) once it advanced.
  auto f = makeFollower(false, 0.0);
  const std::vector<Vec2> pts = leaderTrack();
  const Pose2 start{-0.1, 0.0, 0.0};
  f->reset(start);
  auto deliver = [&](std::size_t i, const Pose2& pose, std::uint64_t tick) {
    const std::vector<Message> inbox = {
        {kTopicPath, "leader", tick, tick, {pts[i].x(), pts[i].y(), static_cast<double>(i)}}};
    ControlOutput out;
    f->compute({tick, 0.0, pose, inbox}, out);
  };
  deliver(0, start, 0);
  deliver(2, start, 1);
  deliver(3, start, 2);
  deliver(4, {1.2, pts[2].y(), 0.0}, 3);  // the step advances past the point at x = 1.0
  const std::vector<Vec2> before = f->track().points();
  deliver(1, {1.2, pts[2].y(), 0.0}, 4);  // belongs between 0 and 2: behind the follower
  EXPECT_EQ(f->stalePoints(), 1u);
  EXPECT_EQ(f->track().points(), before);
}

}  // namespace
}  // namespace formsim
