#include "control/announcer.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

const Schema<AnnouncerParams>& AnnouncerParams::schema() {
  static const Schema<AnnouncerParams> s = Schema<AnnouncerParams>().number(
      "position_period", &AnnouncerParams::position_period, "s", Range::closed(0.0, 60.0),
      "time between position messages to this robot's followers");
  return s;
}

void Announcer::configure(double position_period, double control_period) {
  position_every_ = std::max(1L, std::lround(position_period / control_period));
}

void Announcer::reset() {
  steps_ = 0;
  announced_ = 0;
}

void Announcer::announce(const PathTracker& tracker, const Pose2& pose, bool finished,
                         std::vector<Message>& outbox) {
  const Path& track = tracker.path();
  const std::size_t known = std::min(tracker.passed() + 2, track.size());
  for (; announced_ < known; ++announced_)
    outbox.push_back(
        {kTopicPath,
         "",
         0,
         0,
         {track[announced_].x(), track[announced_].y(), static_cast<double>(announced_)}});
  if (steps_ % position_every_ == 0) {
    outbox.push_back({kTopicPosition, "", 0, 0, {pose.x, pose.y, pose.theta}});
    if (finished) outbox.push_back({kTopicFinish, "", 0, 0, {}});
  }
  ++steps_;
}

}  // namespace formsim
