// spec + seed -> run state -> tick loop -> result. Simulation::step() is the one function that
// owns the tick order, one function per phase:
//   1 sense       encoders are read (the wheel turns of the previous physics step), lasers scan
//   2 localize    odometry integrates the counts; the estimate each controller sees is formed;
//                 a gated robot's gate judges it (localization.until_localized)
//   3 communicate messages due this tick are delivered to inboxes
//   4 control     controllers whose rate divides the tick compute a command (a robot its gate
//                 holds drives the gate's); outboxes are sent
//   5 actuate     commands become wheel speeds (limits), encoders count, bodies get velocities
//   6 physics     Box2D steps by dt; contact events are buffered and counted
//   7 record      RunMetrics and the Recorder get a const TickView of the finished tick;
//                 every record_every ticks the state is recorded
// Time is the integer tick; time in seconds is tick * dt, never accumulated.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "control/controller.hpp"
#include "sensors/laser_scan.hpp"
#include "sim/result.hpp"
#include "sim/spec.hpp"

namespace formsim {

class Simulation {
 public:
  /// Builds the world and the robots; throws ConfigError for a controller that rejects its
  /// parameters or an unknown controller type.
  Simulation(const ScenarioSpec& spec, const ControllerRegistry& registry);
  ~Simulation();
  Simulation(const Simulation&) = delete;
  Simulation& operator=(const Simulation&) = delete;

  /// Advances one tick.
  void step();
  /// True once the duration is reached or every controller is finished.
  bool done() const;
  /// Runs until done().
  void run();

  std::uint64_t tick() const;
  std::size_t robotCount() const;
  Pose2 truePose(std::size_t robot) const;
  Pose2 estimate(std::size_t robot) const;
  Pose2 odometry(std::size_t robot) const;
  Twist command(std::size_t robot) const;
  /// The latest scan the robot's laser took (empty ranges before the first), or nullptr when it
  /// has no laser. A due scan that nothing reads (no recording, no controller or filter asking)
  /// is not cast, so a scan is only as recent as its last reader made it.
  const LaserScan* latestScan(std::size_t robot) const;
  /// The localizer's confidence as of its last update (what the controller sees); null without
  /// AMCL.
  const PoseConfidence* confidence(std::size_t robot) const;
  /// Whether the robot's controller drives this tick (its gate and its formation's start let
  /// it): always true without `localization.until_localized` in the run.
  bool acting(std::size_t robot) const;
  /// Teleports a robot (a "kidnapping"): true pose only, the robot's belief is untouched.
  void teleport(std::size_t robot, const Pose2& pose);

  /// One robot's metrics so far, as result() gives them, without copying the series.
  MetricMap metrics(std::size_t robot) const;
  /// The recorded series and final metrics.
  RunResult result() const;
  /// The same, with the series moved out instead of copied: for the end of a run, after which
  /// the simulation is not stepped or asked again.
  RunResult takeResult();

 private:
  struct State;
  static RunResult collect(State& s, bool take);
  std::unique_ptr<State> state_;
};

/// Runs a scenario to the end.
RunResult runScenario(const ScenarioSpec& spec, const ControllerRegistry& registry);

}  // namespace formsim
