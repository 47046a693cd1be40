#include "control/offset_follower.hpp"

#include <cmath>

#include "path/track.hpp"

namespace formsim {

double offsetFollowerSpeed(const OffsetSpeedParams& p, double to_leader, double to_path_end,
                           bool* waiting) {
  *waiting = false;
  if (p.safety_margin > 0.0 && to_leader < p.safety_margin) {  // 1: wait for the leader
    *waiting = true;
    return 0.0;
  }
  if (to_path_end > p.head_margin) return p.base + p.huge_bonus;           // 2: far behind
  if (to_leader > p.d_target + p.leader_margin) return p.base - p.bonus;   // 3
  if (std::abs(to_leader - p.d_target) <= p.leader_margin) return p.base;  // 4: in the band
  if (to_leader < p.d_target - p.leader_margin) return p.base + p.bonus;   // 5
  return 0.0;                                                              // 6
}

double alongTrackError(const Pose2& leader, const Vec2& offset, const Vec2& follower) {
  const Vec2 target = leader.position() + rotate(offset, leader.theta);
  return (target - follower).dot(Vec2(std::cos(leader.theta), std::sin(leader.theta)));
}

double offsetFollowerSpeedAlongTrack(const OffsetSpeedParams& p, double to_leader,
                                     double to_path_end, double along_error, bool* waiting) {
  *waiting = false;
  if (p.safety_margin > 0.0 && to_leader < p.safety_margin) {  // 1: wait for the leader
    *waiting = true;
    return 0.0;
  }
  if (to_path_end > p.head_margin) return p.base + p.huge_bonus;  // 2: far behind
  if (along_error > p.leader_margin) return p.base + p.bonus;     // behind the point: catch up
  if (along_error < -p.leader_margin) return p.base - p.bonus;    // ahead of it: fall back
  return p.base;                                                  // in the band
}

bool PointFilter::accept(const Vec2& p, std::size_t span) {
  if (mode_ == Mode::kOff || !has_last_) {
    if (has_last_) {
      step_sum_ += (p - last_).norm();
      ++steps_;
    }
    last_ = p;
    has_last_ = true;
    return true;
  }
  const double step = (p - last_).norm();
  bool ok = true;
  if (mode_ == Mode::kLastStep && last_step_ > 0.0) ok = step <= factor_ * last_step_;
  if (mode_ == Mode::kGlobalAverage && steps_ > 0)
    ok = step <= factor_ * (step_sum_ / static_cast<double>(steps_)) * static_cast<double>(span);
  if (!ok) {
    ++rejected_;
    return false;
  }
  last_step_ = step;
  step_sum_ += step / static_cast<double>(std::max<std::size_t>(span, 1));
  ++steps_;
  last_ = p;
  return true;
}

const Schema<OffsetFollowerParams>& OffsetFollowerParams::schema() {
  using O = OffsetFollowerParams;
  using S = OffsetSpeedParams;
  static const Schema<O> s =
      Schema<O>()
          .include(&O::follower, FollowerParams::schema())
          .vec2("offset", &O::offset, "m", Range::closed(-1e3, 1e3),
                "offset in the leader's path frame: [along, left]")
          .boolean("safety", &O::safety, "wait while nearer than safety_margin")
          .choice("speed_rule", &O::speed_rule, {"thesis", "along_track"},
                  "Algorithm 2 rules 3-5 on the distance to the leader (thesis: right only "
                  "ahead of it), or on the signed along-track error to the formation point")
          .number("safety_margin", {&O::speed, &S::safety_margin}, "m", Range::closed(0.0, 100.0),
                  "Algorithm 2 safetyMargin")
          .number("head_margin", {&O::speed, &S::head_margin}, "m", Range::closed(0.0, 100.0),
                  "Algorithm 2 headMargin")
          .number("leader_margin", {&O::speed, &S::leader_margin}, "m", Range::closed(0.0, 100.0),
                  "Algorithm 2 leaderMargin")
          .number("bonus", {&O::speed, &S::bonus}, "m/s", Range::closed(0.0, 10.0),
                  "Algorithm 2 bonus")
          .number("huge_bonus", {&O::speed, &S::huge_bonus}, "m/s", Range::closed(0.0, 10.0),
                  "Algorithm 2 hugeBonus")
          .choice("point_filter", &O::point_filter, {"off", "last_step", "global_average"},
                  "drop computed points whose step is implausible")
          .number("filter_factor", &O::filter_factor, "", Range::closed(1.0, 1000.0),
                  "point filter: allowed multiple");
  return s;
}

void OffsetFollowerParams::validate(const ParamSet& at) const {
  follower.validate(at);
  if (offset.norm() <= 0.0) throw at.error("offset", "the offset must not be zero");
  if (speed.bonus > follower.giovanni.speed) throw at.error("bonus", "must not exceed speed");
}

void OffsetFollowerParams::checkSpeeds(const ParamSet& at, const ControllerContext& context) const {
  const double cap = context.limits.max_speed;
  if (follower.giovanni.speed + speed.huge_bonus > cap)
    throw at.error("huge_bonus",
                   "speed + huge_bonus must stay within the robot's " + formatNumber(cap) + " m/s");
}

void OffsetFollower::configure(const ParamSet& params, const ControllerContext& context) {
  const OffsetFollowerParams p = OffsetFollowerParams::schema().from(params);
  configureCommon(p.follower, params, context);
  p.checkSpeeds(params, context);
  offset_ = p.offset;
  speed_ = p.speed;
  along_track_ = p.speed_rule == "along_track";
  speed_.base = base_speed_;
  if (!p.safety) speed_.safety_margin = 0.0;
  speed_.d_target = offset_.norm();
  filter_mode_ = p.point_filter == "last_step"        ? PointFilter::Mode::kLastStep
                 : p.point_filter == "global_average" ? PointFilter::Mode::kGlobalAverage
                                                      : PointFilter::Mode::kOff;
  filter_factor_ = p.filter_factor;
}

void OffsetFollower::reset(const Pose2& start) {
  FollowerBase::reset(start);
  fold_ = Fold{PointFilter(filter_mode_, filter_factor_), false, Vec2::Zero(), 0};
  folds_.clear();
  folds_.reserve(kReservedTrackPoints);
}

void OffsetFollower::onPathPoint(const Vec2& p, std::size_t index) {
  fold(p, index);
  folds_[index] = fold_;
}

void OffsetFollower::fold(const Vec2& p, std::size_t index) {
  // Step 1: save P_c; for every point after the first, steps 2-6 give the follower's point.
  if (!fold_.has_previous) {
    fold_.has_previous = true;
    fold_.previous = p;
    fold_.last_accepted_index = index;
    return;
  }
  Vec2 q;
  const bool valid = offsetPoint(fold_.previous, p, offset_, &q);
  fold_.previous = p;
  if (!valid) return;
  const std::size_t last = fold_.last_accepted_index;
  if (fold_.filter.accept(q, index > last ? index - last : 1)) {
    appendToTrack(q);
    fold_.last_accepted_index = index;
  }
}

void OffsetFollower::rewind(std::optional<std::size_t> after) {
  fold_ = after ? folds_.at(*after)
                : Fold{PointFilter(filter_mode_, filter_factor_), false, Vec2::Zero(), 0};
  folds_.erase(after ? folds_.upper_bound(*after) : folds_.begin(), folds_.end());
}

void OffsetFollower::step(const Observation& obs, ControlOutput& out) {
  const Vec2 me = obs.pose.position();
  tracker_.advance(me, gains_.lookahead);
  out.cmd = {};
  if (!leader_pose_ || !tracker_.hasSegment()) {
    if (finish_received_ && !stoppedShort()) finished_ = true;
    return;
  }
  const double to_leader = (leader_pose_->position() - me).norm();
  const double to_end = distanceToTrackEnd(
      tracker_.path(), me, std::min(tracker_.passed() + 1, tracker_.path().size() - 1));
  const double speed = along_track_ ? offsetFollowerSpeedAlongTrack(
                                          speed_, to_leader, to_end,
                                          alongTrackError(*leader_pose_, offset_, me), &out.waiting)
                                    : offsetFollowerSpeed(speed_, to_leader, to_end, &out.waiting);
  if (speed > 0.0) out.cmd = tracker_.command(obs.pose, speed, gains_);
  // Done once the leader has finished and the follower reached its last formation point.
  if (finish_received_ && to_end <= speed_.head_margin) finished_ = true;
}

std::optional<FormationGoal> OffsetFollower::formationGoal() const {
  return FormationGoal{FormationGoal::Kind::kOffset, offset_.norm(), speed_.leader_margin, offset_};
}

ControllerInfo OffsetFollower::info() {
  ControllerInfo i;
  i.type = "offset_follower";
  i.description = "keeps a constant offset vector to its leader (thesis 3.3, Algorithm 2)";
  i.params = OffsetFollowerParams::schema().specs();
  i.needs_leader = true;
  i.create = [] { return std::make_unique<OffsetFollower>(); };
  return i;
}

}  // namespace formsim
