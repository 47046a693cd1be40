// What the record phase sees of one finished tick: plain values and spans of const, so nothing
// that records or measures can change the run it observes.
#pragma once

#include <cstddef>
#include <cstdint>
#include <span>

#include "core/pose.hpp"
#include "core/pose_confidence.hpp"

namespace formsim {

/// A reading a sensor took this tick that the run file keeps: one row of series `name`, and its
/// tick's time in series `<name>_time`.
struct Reading {
  const char* name = "";
  std::span<const double> values;
};

/// One robot at the end of a tick. Everything but `truth_before` and `estimate` describes the
/// instant after the physics step, `time`: the record's rows and final metrics compare those.
struct RobotTick {
  Pose2 truth_before;            ///< true pose at the start of the tick (what sensing used)
  Pose2 truth;                   ///< true pose after the physics step
  Pose2 estimate;                ///< the pose the controller saw this tick (at its start)
  Pose2 estimate_now;            ///< the estimate after the step (same instant as truth)
  Pose2 odom;                    ///< the odometry pose after the step
  Twist cmd;                     ///< the command being driven
  bool waiting = false;          ///< held by a safety rule
  bool finished = false;         ///< its controller has reported its task done
  int contacts_begun = 0;        ///< contacts that began in this tick's physics step
  int robot_contacts_begun = 0;  ///< those of them with another robot
  bool touching = false;         ///< in contact after the step
  std::size_t particles = 0;     ///< AMCL's particle count (0 without AMCL)
  /// AMCL's confidence as of its last update (this tick's, if it ran); null without AMCL.
  const PoseConfidence* confidence = nullptr;
  std::span<const Reading> readings;  ///< sensor readings to keep, taken this tick
  /// A gated robot's GateState (control/localization_gate.hpp) as its controller phase left
  /// it: 0 acting; -1 without a gate.
  int gate = -1;
};

/// One finished tick.
struct TickView {
  std::uint64_t tick = 0;  ///< the tick that just ran
  double dt = 0.0;         ///< s
  double time = 0.0;       ///< (tick + 1) * dt, s: the time the state now describes
  std::span<const RobotTick> robots;
};

}  // namespace formsim
