// The immutable description of a run: a loaded, validated scenario. A run is spec + seed ->
// result; nothing else can change it (MuJoCo's mjModel, Drake's System).
#pragma once

#include <Eigen/Core>
#include <array>
#include <cstdint>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "control/controller.hpp"
#include "control/localization_gate.hpp"
#include "core/enum_names.hpp"
#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/random.hpp"
#include "localization/amcl.hpp"
#include "maps/world.hpp"
#include "network/network.hpp"
#include "path/path.hpp"
#include "robot/odometry.hpp"
#include "robot/volksbot.hpp"
#include "safety/barrier_filter.hpp"
#include "sensors/laser.hpp"

namespace formsim {

enum class LocalizationKind { kTruth, kOdometry, kAmcl };

/// The one spelling of each localization kind, indexed by LocalizationKind: what scenario files
/// say and run files record. A new kind adds its enumerator, its name here and its case in
/// `Simulation`'s localize phase.
inline constexpr std::array<std::string_view, 3> kLocalizationNames = {"truth", "odometry", "amcl"};

constexpr std::string_view toString(LocalizationKind k) { return enumName(kLocalizationNames, k); }
/// The kind spelled `text`, or nullopt when it is none.
constexpr std::optional<LocalizationKind> parseLocalizationKind(std::string_view text) {
  return parseEnum<LocalizationKind>(kLocalizationNames, text);
}

struct AmclSpec {
  AmclParams params;
  Pose2 initial_pose;  ///< mean of the initial belief
  /// Which of initial_pose's x, y and yaw the file leaves to the start (nav2's map form may
  /// give some): a start moved after loading (withStarts) moves these.
  std::array<bool, 3> initial_pose_from_start = {true, true, true};
  Eigen::Matrix3d initial_cov = Eigen::Matrix3d::Identity();  ///< x, y, yaw variances
  bool global_localization = false;                           ///< uniform initial particles
  /// Ticks between two particle clouds kept in the run file (`amcl.record_particles`, in Hz,
  /// as a whole number of ticks); 0: none, the default. Typical: 4 (25 Hz at 100 Hz physics).
  std::uint64_t record_particles_every = 0;
};

struct RobotSpec {
  std::string name;
  Pose2 start;
  VolksbotParams body;
  EncoderParams encoders;
  LocalizationKind localization = LocalizationKind::kOdometry;
  std::string controller_type;
  ParamSet controller_params;
  int control_every = 1;     ///< ticks between control steps
  std::optional<Path> path;  ///< the robot's known path
  std::optional<LaserParams> laser;
  bool record_scans = false;     ///< write every scan to the run file
  std::optional<AmclSpec> amcl;  ///< with LocalizationKind::kAmcl
  /// `localization.until_localized` and its keys: the robot acts only on a trusted estimate.
  std::optional<LocalizationGateParams> gate;
  std::string leader;  ///< empty for none
  /// `formation`: what the metrics judge it against instead of its controller's goal.
  std::optional<FormationSpec> formation;
  /// `safety_filter`: the command is filtered after control, the pose announced to every other
  /// robot with a filter (over links with `network`'s settings).
  std::optional<BarrierFilterParams> safety_filter;
};

struct ScenarioSpec {
  std::string name;
  std::string source_file;
  std::uint64_t seed = 1;
  double dt = 0.01;             ///< physics step, s (1 / physics.rate)
  std::uint64_t max_ticks = 0;  ///< duration / dt
  int record_every = 1;         ///< ticks between recorded samples
  /// `record.events`: every robot's contact begins and waiting flags go to the run file.
  bool record_events = false;
  /// s after which formation errors count as steady; < 0: from the first entry into the band.
  double steady_after = -1.0;
  WorldSpec world;
  World built_world;  ///< buildWorld(world): static geometry and sensing grid, made at load
  std::vector<RobotSpec> robots;  ///< creation order = file order
  std::vector<std::string> plugins;
  LinkParams network;  ///< every leader -> follower link
  struct LinkOverride {
    std::string from, to;
    LinkParams params;
  };
  std::vector<LinkOverride> links;  ///< per-link settings replacing `network`
  std::string resolved_yaml;        ///< the scenario with overrides applied and defaults filled
  /// What was accepted but looks wrong (unknown keys of a ROS map YAML), for the user to see.
  std::vector<std::string> warnings;

  /// Linear: for a lookup or two. The loader validates N robots with a hash map instead.
  int robotIndex(const std::string& robot) const {
    for (std::size_t i = 0; i < robots.size(); ++i)
      if (robots[i].name == robot) return static_cast<int>(i);
    return -1;
  }
};

/// What robot `rs`'s controller is told at configuration (by the loader's dry run and the run).
inline ControllerContext controllerContext(const ScenarioSpec& spec, const RobotSpec& rs) {
  ControllerContext ctx;
  ctx.robot = rs.name;
  ctx.leader = rs.leader;
  ctx.period = spec.dt * rs.control_every;
  ctx.path = rs.path ? &*rs.path : nullptr;
  ctx.limits.max_speed = rs.body.maxSpeed();
  ctx.limits.max_angular_speed = rs.body.maxAngularSpeed();
  ctx.seed = streamSeed(spec.seed, rs.name, "controller");
  ctx.tick_period = spec.dt;
  ctx.robot_exists = [&spec](const std::string& name) { return spec.robotIndex(name) >= 0; };
  return ctx;
}

}  // namespace formsim
