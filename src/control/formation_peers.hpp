// What the baseline formation controllers (issue 24) share: they steer on other robots'
// broadcast poses, not on a track. PeerTracker keeps one robot's newest pose and estimates its
// velocity from successive messages; FormationController reads the inbox into them, broadcasts
// the robot's own pose (so any of them can lead another) and relays the finish.
#pragma once

#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "control/announcer.hpp"
#include "control/controller.hpp"
#include "control/formation_law.hpp"
#include "core/schema.hpp"

namespace formsim {

/// One robot as the network shows it: its newest broadcast pose and, from the two newest, its
/// unicycle velocity. Messages are judged by the tick they were sent at, so a late one (jitter)
/// is ignored, and the velocity spans the true time between the two poses (a loss only widens
/// it).
class PeerTracker {
 public:
  void reset() { *this = PeerTracker{}; }
  void receive(const Pose2& pose, std::uint64_t sent_tick, double tick_period);
  bool known() const { return has_pose_; }
  /// The peer's motion at tick `now`: its pose moved on at its estimated velocity over the
  /// message's age when `extrapolate`, else the pose as sent.
  PeerMotion motion(std::uint64_t now, double tick_period, bool extrapolate) const;
  std::uint64_t sentTick() const { return sent_tick_; }

 private:
  bool has_pose_ = false;
  Pose2 pose_;
  std::uint64_t sent_tick_ = 0;
  double v_ = 0.0, omega_ = 0.0;
};

/// A unicycle driven at (v, omega) for `dt` seconds from `p` (exact arcs).
Pose2 driveArc(const Pose2& p, double v, double omega, double dt);

/// The parameters every baseline formation controller has.
struct FormationCommonParams {
  double max_speed = 0.5;      ///< m/s, |v| is clipped to this
  double max_turn_rate = 2.0;  ///< rad/s, |omega| is clipped to this
  /// Predict a peer's pose to now from its broadcast velocity (undoes the link's latency).
  bool extrapolate = true;
  double band = 0.1;  ///< m, formation error counted as "in formation"
  AnnouncerParams announce;

  static const Schema<FormationCommonParams>& schema();
  /// max_speed and max_turn_rate within the robot's limits.
  void checkLimits(const ParamSet& at, const ControllerContext& context) const;
};

/// The robot names a parameter lists ("a, b" or "a b"), checked against the scenario: an unknown
/// robot, the robot itself or a repeat is a ConfigError naming the key. `allow_empty` false:
/// an empty list is one too.
std::vector<std::string> robotNames(const ParamSet& params, const std::string& key,
                                    const ControllerContext& context, bool allow_empty);

class FormationController : public Controller {
 public:
  void reset(const Pose2& start) override;
  void compute(const Observation& obs, ControlOutput& out) final;
  bool finished() const override { return finished_; }
  std::vector<std::string> listensTo() const override { return listens_; }

 protected:
  /// Takes the common parameters; `listens` are the robots besides the leader it hears.
  void configureCommon(const FormationCommonParams& p, const ParamSet& params,
                       const ControllerContext& context, std::vector<std::string> listens);
  /// The command of one control step, or empty while the robots it steers by are unknown
  /// (the robot then stands). May add messages of its own to out.outbox.
  virtual std::optional<Twist> command(const Observation& obs, ControlOutput& out) = 0;
  /// A message of another topic than position and finish.
  virtual void receive(const Message& /*m*/) {}

  /// The tracker of robot `name` (the leader or a listened robot); null for any other.
  const PeerTracker* peer(const std::string& name) const;
  PeerMotion motionOf(const PeerTracker& t, std::uint64_t now) const {
    return t.motion(now, tick_period_, extrapolate_);
  }
  /// True every position period (the first step included): when broadcasts go out.
  bool broadcastStep() const { return steps_ % position_every_ == 0; }

  std::string robot_, leader_;
  double tick_period_ = 0.01;
  double max_speed_ = 0.5, max_turn_rate_ = 2.0;
  bool extrapolate_ = true;
  double band_ = 0.1;

 private:
  std::vector<std::string> listens_;
  std::vector<std::pair<std::string, PeerTracker>> peers_;  // leader first, then listens_
  long position_every_ = 10;
  long steps_ = 0;
  bool finish_received_ = false;
  bool finished_ = false;
};

}  // namespace formsim
