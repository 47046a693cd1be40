// The controller interface. A controller sees only what a real robot's controller would: its
// parameters, its own pose estimate and the messages it received. It never touches the world,
// the physics or the true pose (ARGoS's CCI_Controller, nav2's nav2_core::Controller).
#pragma once

#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <span>
#include <string>
#include <vector>

#include "core/formation_goal.hpp"
#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/pose_confidence.hpp"
#include "network/message.hpp"
#include "path/path.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

/// What the robot's body can do (from its VolksbotParams): commands beyond these are clipped by
/// the drive, so a controller validates its speeds against them.
struct BodyLimits {
  double max_speed = 0.0;          ///< m/s forward: max_wheel_speed * wheel_radius
  double max_angular_speed = 0.0;  ///< rad/s turning on the spot: 2 max_speed / wheel_separation
};

/// What a controller is told once, at configuration.
struct ControllerContext {
  std::string robot;           ///< this robot's name
  std::string leader;          ///< the robot it follows, empty for none
  double period = 0.01;        ///< time between two compute() calls, s
  const Path* path = nullptr;  ///< the robot's known path, if the scenario gives one
  BodyLimits limits;           ///< this robot's body limits
  /// Seed of this controller's own random stream (streamSeed(run seed, robot, "controller")):
  /// a controller that draws random numbers seeds one RandomStream with it, so that runs repeat.
  std::uint64_t seed = 0;
  double tick_period = 0.01;  ///< s per simulation tick (Message::sent_tick counts them)
  /// True for the name of a robot in the scenario, to check names a parameter lists; valid
  /// during configure() only (it reads the scenario). Empty: every name is taken as known.
  std::function<bool(const std::string&)> robot_exists;
};

/// What a controller sees at each of its control steps.
struct Observation {
  std::uint64_t tick = 0;          ///< simulation tick
  double time = 0.0;               ///< tick * dt, s
  Pose2 pose;                      ///< the pose from this robot's localization
  std::span<const Message> inbox;  ///< messages delivered since the previous control step
  /// The laser scan taken this tick, in the laser's frame (robots.<name>.laser.mount); null
  /// when the robot has no laser or none was due this tick (laser.every). Only controllers
  /// whose ControllerInfo says reads_laser get one: a scan nobody reads is not cast.
  const LaserScan* scan = nullptr;
  /// How sure the localizer is of `pose`, as of its last filter update (its covariance, best
  /// cluster, recovery signal and the localized rule); null when the robot's localization says
  /// nothing of it (truth, odometry).
  const PoseConfidence* confidence = nullptr;
};

/// What a controller produces at a control step.
struct ControlOutput {
  Twist cmd;                    ///< held until the next control step
  std::vector<Message> outbox;  ///< broadcast to the robots that follow this one
  bool waiting = false;         ///< stopped by a safety rule (counted as wait_time)
};

class Controller {
 public:
  virtual ~Controller() = default;
  /// Reads validated parameters; throws ConfigError (via params.error) for bad combinations.
  virtual void configure(const ParamSet& params, const ControllerContext& context) = 0;
  /// Clears all memory; called before the first step with the initial pose estimate.
  virtual void reset(const Pose2& start) = 0;
  /// One control step.
  virtual void compute(const Observation& obs, ControlOutput& out) = 0;
  /// True once the controller's task is done; a run ends when every controller is finished.
  virtual bool finished() const = 0;
  /// The formation this controller holds, if it is a follower.
  virtual std::optional<FormationGoal> formationGoal() const { return std::nullopt; }
  /// Robots besides its leader whose broadcasts this controller needs (e.g. its neighbours in a
  /// consensus graph): the run adds a link from each to this robot. Valid after configure().
  virtual std::vector<std::string> listensTo() const { return {}; }
};

/// A registry entry: everything `formsim list controllers` prints and the loader validates.
struct ControllerInfo {
  std::string type;
  std::string description;  ///< one line
  std::vector<ParamSpec> params;
  bool needs_path = false;    ///< requires robots.<name>.path
  bool needs_leader = false;  ///< requires robots.<name>.leader
  bool reads_laser = false;   ///< gets Observation::scan when the robot has a laser
  std::function<std::unique_ptr<Controller>()> create;
};

/// The table of controller types: the built-ins, then any plugins. Explicit, no static
/// self-registration (which silently vanishes when linked from a static library).
class ControllerRegistry {
 public:
  /// Throws std::invalid_argument if the type is already taken.
  void add(ControllerInfo info);
  const ControllerInfo* find(const std::string& type) const;
  const std::vector<ControllerInfo>& entries() const { return entries_; }
  std::string typeList() const;  ///< "a, b, c"
  /// The plugins loaded into this registry (loadControllerPlugin), as named: a scenario loaded
  /// again into a copy (every combination of a sweep) finds its plugins' types there already.
  bool hasPlugin(const std::string& library) const;
  void addPlugin(const std::string& library) { plugins_.push_back(library); }

 private:
  std::vector<ControllerInfo> entries_;
  std::vector<std::string> plugins_;
};

/// The registry holding every built-in controller.
ControllerRegistry builtinControllers();

}  // namespace formsim
