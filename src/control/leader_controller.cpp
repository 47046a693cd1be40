#include "control/leader_controller.hpp"

#include <cmath>

namespace formsim {

Message pathMessage(const Vec2& p, std::size_t index) {
  return {kTopicPath, "", 0, 0, {p.x(), p.y(), static_cast<double>(index)}};
}

Message positionMessage(const Pose2& p) { return {kTopicPosition, "", 0, 0, {p.x, p.y, p.theta}}; }

long stepsFor(double period_s, double control_period) {
  return std::max(1L, std::lround(period_s / control_period));
}

void LeaderController::configure(const ParamSet& params, const ControllerContext& context) {
  GiovanniController::configure(params, context);
  position_every_ = stepsFor(params.number("position_period"), context.period);
}

void LeaderController::reset(const Pose2& start) {
  GiovanniController::reset(start);
  steps_ = 0;
  announced_ = 0;
}

void LeaderController::compute(const Observation& obs, ControlOutput& out) {
  GiovanniController::compute(obs, out);
  // Announce every point up to the next unpassed one: the followers' track grows as the leader
  // drives, and j - 1 in (3.4), the number of received points minus 2, is the last point the
  // leader passed.
  const std::size_t known = std::min(tracker_.passed() + 2, path_.size());
  for (; announced_ < known; ++announced_)
    out.outbox.push_back(pathMessage(path_[announced_], announced_));
  if (steps_ % position_every_ == 0) {
    out.outbox.push_back(positionMessage(obs.pose));
    // Repeated while finished, so a lossy link cannot swallow the only notice.
    if (finished()) out.outbox.push_back({kTopicFinish, "", 0, 0, {}});
  }
  ++steps_;
}

ControllerInfo LeaderController::info() {
  ControllerInfo i;
  i.type = "leader";
  i.description = "Giovanni path follower that broadcasts path points, position and finish";
  i.params = giovanniParamSpecs();
  i.params.push_back(
      ParamSpec::number("position_period", 0.1, "s", "time between position messages", 0.0, 60.0));
  i.needs_path = true;
  i.create = [] { return std::make_unique<LeaderController>(); };
  return i;
}

}  // namespace formsim
