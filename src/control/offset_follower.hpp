// `offset_follower`: keeps a constant offset vector to its leader (thesis 3.3): it builds its
// own path from the leader's path points shifted by the rotated offset (3.3.1, (3.6)), filters
// implausible points, and sets its speed by Algorithm 2.
#pragma once

#include <cmath>
#include <string>

#include "control/follower_base.hpp"
#include "core/flat_map.hpp"

namespace formsim {

struct OffsetSpeedParams {
  double base = 0.3;                 ///< m/s
  double safety_margin = 0.5;        ///< m, wait when nearer to the leader; <= 0 disables the rule
  double head_margin = 0.4;          ///< m, boost when farther than this from the path end
  double leader_margin = 0.1;        ///< m, band around d_target
  double bonus = 0.1;                ///< m/s
  double huge_bonus = 0.2;           ///< m/s
  double d_target = std::sqrt(2.0);  ///< m, |offset|
};

/// Algorithm 2 as the reading notes restore it, branch by branch. Returns the speed (m/s);
/// sets *waiting when the safety rule stopped the robot.
double offsetFollowerSpeed(const OffsetSpeedParams& p, double distance_to_leader,
                           double distance_to_path_end, bool* waiting);

/// The signed along-track error to the formation point (m): how far the point leader + R(theta)
/// offset lies ahead of `follower` along the leader's heading. > 0: the follower is behind it.
double alongTrackError(const Pose2& leader, const Vec2& offset, const Vec2& follower);

/// Algorithm 2 with rules 3-5 on the signed along-track error instead of the distance to the
/// leader (speed_rule: along_track). The thesis's rule 3 ("too far => slower") holds only for a
/// follower ahead of its leader; this one is right in all four quadrants of the offset: behind
/// the formation point (along_error > leader_margin) => faster, ahead of it => slower. Rules 1
/// (safety) and 2 (far from the path end) are the thesis's.
double offsetFollowerSpeedAlongTrack(const OffsetSpeedParams& p, double distance_to_leader,
                                     double distance_to_path_end, double along_error,
                                     bool* waiting);

/// The point filter of 3.3.2. kLastStep compares a new point's step to the last accepted step
/// (the thesis's filter: after a communication gap every later point is rejected). kGlobalAverage
/// compares it to the average accepted step times the number of leader points it spans, so a gap
/// of k lost messages allows k steps (the thesis's suggested improvement, made gap-aware).
class PointFilter {
 public:
  enum class Mode { kOff, kLastStep, kGlobalAverage };
  PointFilter() = default;
  PointFilter(Mode mode, double factor) : mode_(mode), factor_(factor) {}

  /// `span` = leader index difference to the last accepted point (1 without loss).
  bool accept(const Vec2& p, std::size_t span);
  std::size_t rejected() const { return rejected_; }

 private:
  Mode mode_ = Mode::kOff;
  double factor_ = 3.0;
  bool has_last_ = false;
  Vec2 last_ = Vec2::Zero();
  double last_step_ = -1.0;  // < 0 until two points were accepted
  double step_sum_ = 0.0;
  std::size_t steps_ = 0, rejected_ = 0;
};

struct OffsetFollowerParams {
  FollowerParams follower;
  Vec2 offset = Vec2(1.0, 1.0);       ///< m, in the leader's path frame: [along, left]
  bool safety = true;                 ///< wait while nearer than safety_margin
  std::string speed_rule = "thesis";  ///< thesis | along_track (rules 3-5 of Algorithm 2)
  OffsetSpeedParams speed;  ///< Algorithm 2's margins and bonuses (base and d_target derived)
  std::string point_filter = "off";  ///< off | last_step | global_average
  double filter_factor = 3.0;        ///< point filter: allowed multiple

  void validate(const ParamSet& at) const;
  /// speed + huge_bonus within the robot's max forward speed.
  void checkSpeeds(const ParamSet& at, const ControllerContext& context) const;
  static const Schema<OffsetFollowerParams>& schema();
};

class OffsetFollower : public FollowerBase {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  std::optional<FormationGoal> formationGoal() const override;

  static ControllerInfo info();

 protected:
  void onPathPoint(const Vec2& p, std::size_t index) override;
  void rewind(std::optional<std::size_t> after) override;
  void step(const Observation& obs, ControlOutput& out) override;

 private:
  /// Steps 1-6 of 3.3.1 for one leader point, then the point filter.
  void fold(const Vec2& p, std::size_t index);

  Vec2 offset_ = Vec2::Zero();
  OffsetSpeedParams speed_;
  bool along_track_ = false;  // speed_rule: along_track
  PointFilter::Mode filter_mode_ = PointFilter::Mode::kOff;
  double filter_factor_ = 1.0;
  // What folding the leader's points in leaves behind; kept per leader point, so a late point
  // can be folded in from its predecessor on.
  struct Fold {
    PointFilter filter;
    bool has_previous = false;
    Vec2 previous = Vec2::Zero();         // P_p: the previous leader point, in leader order
    std::size_t last_accepted_index = 0;  // leader index of the last accepted point
  };
  Fold fold_;
  FlatMap<std::size_t, Fold> folds_;  // leader index -> fold_ right after it was folded in
};

}  // namespace formsim
