// What a robot tells the robots that follow it (thesis 3.1), shared by the leader and by every
// follower (which is a leader to its own followers): each point of its track as it begins the
// segment ending there ("path", [x, y, index]), its pose every position period ("position"),
// and "finish", repeated at the position rate so a lossy link cannot swallow the only notice.
#pragma once

#include <cstddef>
#include <vector>

#include "control/path_tracker.hpp"
#include "core/schema.hpp"
#include "network/message.hpp"

namespace formsim {

/// What a leader (or a follower, to its own followers) announces how often.
struct AnnouncerParams {
  double position_period = 0.1;  ///< s between position messages (10 Hz)
  static const Schema<AnnouncerParams>& schema();
};

class Announcer {
 public:
  /// `position_period` and `control_period` in s; positions go out at least every step.
  void configure(double position_period, double control_period);
  void reset();
  /// Appends this control step's messages. Points up to the next unpassed one are announced,
  /// so a follower's j - 1 in (3.4), received points minus 2, is the last point passed.
  void announce(const PathTracker& tracker, const Pose2& pose, bool finished,
                std::vector<Message>& outbox);

 private:
  long position_every_ = 10;  // control steps between position messages
  long steps_ = 0;
  std::size_t announced_ = 0;  // track points sent so far
};

}  // namespace formsim
