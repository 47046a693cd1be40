#include "control/follower_base.hpp"

#include <algorithm>
#include <cmath>

#include "control/giovanni_controller.hpp"

namespace formsim {

std::vector<ParamSpec> FollowerBase::commonParamSpecs() {
  std::vector<ParamSpec> p = giovanniParamSpecs();
  p.push_back(ParamSpec::number("max_segment", 0.0, "m",
                                "split received segments longer than this; 0 = off", 0.0, 100.0));
  p.push_back(ParamSpec::number("position_period", 0.1, "s",
                                "time between position messages to this robot's followers", 0.0,
                                60.0));
  return p;
}

void FollowerBase::configureCommon(const ParamSet& params, const ControllerContext& context) {
  gains_ = readGiovanniGains(params);
  base_speed_ = params.number("speed");
  max_segment_ = params.number("max_segment");
  announcer_.configure(params.number("position_period"), context.period);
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
      onPathPoint({m.data[0], m.data[1]}, static_cast<std::size_t>(m.data[2]));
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
