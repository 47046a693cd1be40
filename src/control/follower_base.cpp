#include "control/follower_base.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

const Schema<FollowerParams>& FollowerParams::schema() {
  using F = FollowerParams;
  static const Schema<F> s =
      Schema<F>()
          .include(&F::giovanni, GiovanniParams::schema())
          .number("max_segment", &F::max_segment, "m", Range::closed(0.0, 100.0),
                  "split received segments longer than this; 0 = off")
          .choice("point_order", &F::point_order, {"leader_index", "arrival"},
                  "leader_index: received points go in the leader's order (late ones in place, "
                  "repeats ignored); arrival: as they arrive (the thesis's followers, to study "
                  "what link jitter does to them)")
          .include(&F::announce, AnnouncerParams::schema());
  return s;
}

void FollowerBase::configureCommon(const FollowerParams& p, const ParamSet& params,
                                   const ControllerContext& context) {
  p.giovanni.checkSpeed(params, context);
  gains_ = p.giovanni.gains;
  base_speed_ = p.giovanni.speed;
  max_segment_ = p.max_segment;
  arrival_order_ = p.point_order == "arrival";
  p.giovanni.applyGoal(tracker_);
  announcer_.configure(p.announce.position_period, context.period);
  if (context.leader.empty()) throw params.error("type", "a follower needs a leader");
}

void FollowerBase::reset(const Pose2& start) {
  // The track starts where the follower stands, so a follower behind the leader's first point
  // drives to it along the track (and (3.4) counts that stretch).
  tracker_.setPath(Path({start.position()}));
  leader_pose_.reset();
  finish_received_ = false;
  finished_ = false;
  announcer_.reset();
  received_.clear();
  received_.reserve(kReservedTrackPoints);
  tracker_.reserve(kReservedTrackPoints);
  stale_ = duplicates_ = 0;
  arrivals_ = 0;
}

void FollowerBase::receivePathPoint(const Vec2& p, std::size_t index) {
  if (arrival_order_) {
    onPathPoint(p, arrivals_++);
    return;
  }
  // The track holds only the start until the first leader point is folded in.
  constexpr std::size_t kInitialTrack = 1;
  const Placement pl = placePathPoint(received_, index, kInitialTrack, tracker_.passed());
  switch (pl.place) {
    case PointPlace::kDuplicate:
      ++duplicates_;
      return;
    case PointPlace::kStale:
      ++stale_;
      return;
    case PointPlace::kAppend:
      onPathPoint(p, index);
      received_[index] = {p, tracker_.path().size()};
      return;
    case PointPlace::kInsert:
      break;
  }
  // A late point: cut the track back to its predecessor and fold in again, in leader order,
  // everything from the late point on, so the track is the one in-order delivery would build.
  tracker_.truncate(pl.keep);
  rewind(pl.after);
  received_[index] = {p, 0};
  for (auto it = received_.find(index); it != received_.end(); ++it) {
    onPathPoint(it->second.p, it->first);
    it->second.track_size = tracker_.path().size();
  }
}

void FollowerBase::appendToTrack(const Vec2& p) {
  const Path& track = tracker_.path();
  if (max_segment_ > 0.0 && !track.empty()) {
    const Vec2 from = track[track.size() - 1];
    const int parts = static_cast<int>(std::ceil((p - from).norm() / max_segment_ - 1e-12));
    for (int k = 1; k < parts; ++k)
      tracker_.appendPoint(from + (static_cast<double>(k) / parts) * (p - from));
  }
  tracker_.appendPoint(p);
}

void FollowerBase::compute(const Observation& obs, ControlOutput& out) {
  for (const Message& m : obs.inbox) {
    if (m.topic == kTopicPath && m.data.size() >= 3) {
      receivePathPoint({m.data[0], m.data[1]}, static_cast<std::size_t>(m.data[2]));
    } else if (m.topic == kTopicPosition && m.data.size() >= 3) {
      leader_pose_ = Pose2{m.data[0], m.data[1], m.data[2]};
    } else if (m.topic == kTopicFinish) {
      finish_received_ = true;
    }
  }
  step(obs, out);
  announcer_.announce(tracker_, obs.pose, finished(), out.outbox);
}

}  // namespace formsim
