// `distance_follower`: keeps d_target behind its leader on the leader's own track
// (thesis 3.2.1, Algorithm 1), with a constant or a multi-step hysteresis speed.
#pragma once

#include <string>

#include "control/follower_base.hpp"

namespace formsim {

/// The multi-step speed controller with hysteresis (the thesis gives no listing; this design is
/// documented in docs/controllers.md). Level 0 drives at the base speed, level 1 adds `bonus`,
/// level 2 adds `huge_bonus`. The level changes only when d leaves the band
/// |d - d_target| <= leader_margin: above the band it rises to 1, or to 2 beyond far_margin;
/// it falls back to 0 only once d has come down to d_target, so inside the band the level
/// holds and there is no chattering at the band's edges.
struct HysteresisSpeed {
  double d_target = 2.0, leader_margin = 0.1, far_margin = 0.5;
  double bonus = 0.1, huge_bonus = 0.2;
  int level = 0;

  /// Updates the level from d (m) and returns the speed bonus (m/s).
  double update(double d);
};

struct DistanceFollowerParams {
  FollowerParams follower;
  std::string speed_control = "constant";  ///< constant | hysteresis
  HysteresisSpeed hysteresis;              ///< d_target, the margins and the bonuses

  void validate(const ParamSet& at) const;
  /// speed + bonus and speed + huge_bonus within the robot's max forward speed.
  void checkSpeeds(const ParamSet& at, const ControllerContext& context) const;
  static const Schema<DistanceFollowerParams>& schema();
};

class DistanceFollower : public FollowerBase {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  std::optional<FormationGoal> formationGoal() const override;

  static ControllerInfo info();

  /// (3.4) as the follower sees it, NaN until the leader has announced two points and its
  /// position.
  double distance() const { return d_; }

 protected:
  void onPathPoint(const Vec2& p, std::size_t index) override;
  void rewind(std::optional<std::size_t> after) override;
  void step(const Observation& obs, ControlOutput& out) override;

 private:
  double d_target_ = 0.0;
  double leader_margin_ = 0.0;
  bool hysteresis_ = false;
  HysteresisSpeed speed_control_;
  FlatMap<std::size_t, std::size_t> track_index_;  // leader point index -> own track index
  std::size_t received_ = 0;
  bool release_ = false;
  double d_ = 0.0;
};

}  // namespace formsim
