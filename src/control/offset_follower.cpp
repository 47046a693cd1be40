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

void OffsetFollower::configure(const ParamSet& params, const ControllerContext& context) {
  configureCommon(params, context);
  const std::vector<double>& o = params.vec("offset");
  offset_ = {o[0], o[1]};
  if (offset_.norm() <= 0.0) throw params.error("offset", "the offset must not be zero");
  speed_.base = base_speed_;
  speed_.safety_margin = params.flag("safety") ? params.number("safety_margin") : 0.0;
  speed_.head_margin = params.number("head_margin");
  speed_.leader_margin = params.number("leader_margin");
  speed_.bonus = params.number("bonus");
  speed_.huge_bonus = params.number("huge_bonus");
  speed_.d_target = offset_.norm();
  if (speed_.bonus > speed_.base) throw params.error("bonus", "must not exceed speed");
  if (speed_.base + speed_.huge_bonus > 0.8)
    throw params.error("huge_bonus", "speed + huge_bonus must stay within the robot's 0.8 m/s");
  const std::string& mode = params.text("point_filter");
  filter_mode_ = mode == "last_step"        ? PointFilter::Mode::kLastStep
                 : mode == "global_average" ? PointFilter::Mode::kGlobalAverage
                                            : PointFilter::Mode::kOff;
  filter_factor_ = params.number("filter_factor");
}

void OffsetFollower::reset(const Pose2& start) {
  FollowerBase::reset(start);
  filter_ = PointFilter(filter_mode_, filter_factor_);
  has_previous_ = false;
  last_accepted_index_ = 0;
}

void OffsetFollower::onPathPoint(const Vec2& p, std::size_t index) {
  // Step 1: save P_c; for every point after the first, steps 2-6 give the follower's point.
  if (!has_previous_) {
    has_previous_ = true;
    previous_ = p;
    last_accepted_index_ = index;
    return;
  }
  Vec2 q;
  const bool valid = offsetPoint(previous_, p, offset_, &q);
  previous_ = p;
  if (!valid) return;
  if (filter_.accept(q, index > last_accepted_index_ ? index - last_accepted_index_ : 1)) {
    appendToTrack(q);
    last_accepted_index_ = index;
  }
}

void OffsetFollower::step(const Observation& obs, ControlOutput& out) {
  const Vec2 me = obs.pose.position();
  tracker_.advance(me, gains_.lookahead);
  out.cmd = {};
  if (!leader_pose_ || !tracker_.hasSegment()) {
    if (finish_received_) finished_ = true;
    return;
  }
  const double to_leader = (leader_pose_->position() - me).norm();
  const double to_end = distanceToTrackEnd(
      tracker_.path(), me, std::min(tracker_.passed() + 1, tracker_.path().size() - 1));
  const double speed = offsetFollowerSpeed(speed_, to_leader, to_end, &out.waiting);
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
  i.params = commonParamSpecs();
  i.params.push_back(ParamSpec::vector("offset", {1.0, 1.0}, 2, "m",
                                       "offset in the leader's path frame: [along, left]"));
  i.params.push_back(ParamSpec::boolean("safety", true, "wait while nearer than safety_margin"));
  i.params.push_back(
      ParamSpec::number("safety_margin", 0.5, "m", "Algorithm 2 safetyMargin", 0.0, 100.0));
  i.params.push_back(
      ParamSpec::number("head_margin", 0.4, "m", "Algorithm 2 headMargin", 0.0, 100.0));
  i.params.push_back(
      ParamSpec::number("leader_margin", 0.1, "m", "Algorithm 2 leaderMargin", 0.0, 100.0));
  i.params.push_back(ParamSpec::number("bonus", 0.1, "m/s", "Algorithm 2 bonus", 0.0, 0.8));
  i.params.push_back(
      ParamSpec::number("huge_bonus", 0.2, "m/s", "Algorithm 2 hugeBonus", 0.0, 0.8));
  i.params.push_back(ParamSpec::choice("point_filter", "off",
                                       {"off", "last_step", "global_average"},
                                       "drop computed points whose step is implausible"));
  i.params.push_back(
      ParamSpec::number("filter_factor", 3.0, "", "point filter: allowed multiple", 1.0, 1000.0));
  i.needs_leader = true;
  i.create = [] { return std::make_unique<OffsetFollower>(); };
  return i;
}

}  // namespace formsim
