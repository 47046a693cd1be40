#include "control/distance_follower.hpp"

#include <cmath>
#include <limits>

#include "path/track.hpp"

namespace formsim {

double HysteresisSpeed::update(double d) {
  if (d > d_target + leader_margin) {
    level = std::max(level, d > d_target + far_margin ? 2 : 1);
  } else if (d <= d_target) {
    level = 0;
  }
  return level == 2 ? huge_bonus : level == 1 ? bonus : 0.0;
}

const Schema<DistanceFollowerParams>& DistanceFollowerParams::schema() {
  using D = DistanceFollowerParams;
  using H = HysteresisSpeed;
  static const Schema<D> s =
      Schema<D>()
          .include(&D::follower, FollowerParams::schema())
          .number("d_target", {&D::hysteresis, &H::d_target}, "m", Range::closed(0.0, 100.0),
                  "distance along the track (3.4)")
          .choice("speed_control", &D::speed_control, {"constant", "hysteresis"},
                  "constant base speed, or multi-step with hysteresis")
          .number("leader_margin", {&D::hysteresis, &H::leader_margin}, "m",
                  Range::closed(0.0, 10.0), "half-width of the band around d_target")
          .number("far_margin", {&D::hysteresis, &H::far_margin}, "m", Range::closed(0.0, 100.0),
                  "hysteresis: beyond d_target + this use huge_bonus")
          .number("bonus", {&D::hysteresis, &H::bonus}, "m/s", Range::closed(0.0, 10.0),
                  "hysteresis: level-1 speed bonus")
          .number("huge_bonus", {&D::hysteresis, &H::huge_bonus}, "m/s", Range::closed(0.0, 10.0),
                  "hysteresis: level-2 speed bonus");
  return s;
}

void DistanceFollowerParams::validate(const ParamSet& at) const {
  follower.validate(at);
  if (hysteresis.far_margin < hysteresis.leader_margin)
    throw at.error("far_margin", "must be >= leader_margin");
}

void DistanceFollowerParams::checkSpeeds(const ParamSet& at,
                                         const ControllerContext& context) const {
  const double base = follower.giovanni.speed, cap = context.limits.max_speed;
  if (base + hysteresis.huge_bonus > cap || base + hysteresis.bonus > cap)
    throw at.error("huge_bonus",
                   "speed + bonus must stay within the robot's " + formatNumber(cap) + " m/s");
}

void DistanceFollower::configure(const ParamSet& params, const ControllerContext& context) {
  const DistanceFollowerParams p = DistanceFollowerParams::schema().from(params);
  configureCommon(p.follower, params, context);
  p.checkSpeeds(params, context);
  d_target_ = p.hysteresis.d_target;
  leader_margin_ = p.hysteresis.leader_margin;
  hysteresis_ = p.speed_control == "hysteresis";
  speed_control_ = p.hysteresis;
}

void DistanceFollower::reset(const Pose2& start) {
  FollowerBase::reset(start);
  track_index_.clear();
  track_index_.reserve(kReservedTrackPoints);
  received_ = 0;
  release_ = false;
  d_ = std::numeric_limits<double>::quiet_NaN();
  speed_control_.level = 0;
}

void DistanceFollower::onPathPoint(const Vec2& p, std::size_t index) {
  appendToTrack(p);
  track_index_[index] = tracker_.path().size() - 1;
  received_ = std::max(received_, index + 1);
}

void DistanceFollower::rewind(std::optional<std::size_t> after) {
  // The points after `after` are folded in again; received_ (the newest index + 1) stays.
  track_index_.erase(after ? track_index_.upper_bound(*after) : track_index_.begin(),
                     track_index_.end());
}

void DistanceFollower::step(const Observation& obs, ControlOutput& out) {
  const Vec2 me = obs.pose.position();
  const std::size_t new_points = tracker_.advance(me, gains_.lookahead);

  // (3.4): j = received - 1, so the leader's last passed point is received - 2.
  d_ = std::numeric_limits<double>::quiet_NaN();
  if (leader_pose_ && received_ >= 2 && track_index_.count(received_ - 2)) {
    const std::size_t last_passed = track_index_.at(received_ - 2);
    const std::size_t target = std::min(tracker_.passed() + 1, tracker_.path().size() - 1);
    d_ = trackDistance(tracker_.path(), me, target, leader_pose_->position(), last_passed);
  }

  // Algorithm 1: a new segment must be released again by d > d_target.
  if (new_points > 0) release_ = false;
  if (!release_ && std::isfinite(d_) && d_ > d_target_) release_ = true;

  double speed = base_speed_;
  if (hysteresis_ && std::isfinite(d_)) speed += speed_control_.update(d_);
  if (release_ && tracker_.hasSegment()) {
    out.cmd = tracker_.command(obs.pose, speed, gains_);
  } else {
    out.cmd = {};
    // After the finish notice the follower holds d_target: stopped is done (unless a goal
    // reached early stopped it short, see FollowerBase::stoppedShort).
    if (finish_received_ && !stoppedShort()) finished_ = true;
  }
  if (finish_received_ && tracker_.reachedFinalEnd()) finished_ = true;
}

std::optional<FormationGoal> DistanceFollower::formationGoal() const {
  return FormationGoal{FormationGoal::Kind::kAlongTrack, d_target_, leader_margin_, Vec2::Zero()};
}

ControllerInfo DistanceFollower::info() {
  ControllerInfo i;
  i.type = "distance_follower";
  i.description = "keeps d_target behind its leader on the same track (thesis Algorithm 1)";
  i.params = DistanceFollowerParams::schema().specs();
  i.needs_leader = true;
  i.create = [] { return std::make_unique<DistanceFollower>(); };
  return i;
}

}  // namespace formsim
