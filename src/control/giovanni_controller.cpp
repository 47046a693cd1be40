#include "control/giovanni_controller.hpp"

namespace formsim {

const Schema<GiovanniParams>& GiovanniParams::schema() {
  using G = GiovanniParams;
  static const Schema<G> s =
      Schema<G>()
          .number("speed", &G::speed, "m/s", Range::closed(0.0, 10.0),
                  "constant forward speed u, at most the robot's max forward speed")
          .number("h", {&G::gains, &GiovanniGains::h}, "", Range::closed(1.0, 1e6),
                  "Indiveri gain h, > 1 (2.6)")
          .number("beta", {&G::gains, &GiovanniGains::beta}, "", Range::closed(2.0, 1e6),
                  "Indiveri gain beta, 2 < beta < h + 1 (2.6)")
          .number("e_min", {&G::gains, &GiovanniGains::min_distance}, "m",
                  Range::closed(1e-4, 10.0), "floor on e in (2.5), keeps c finite on the target")
          .number("lookahead", {&G::gains, &GiovanniGains::lookahead}, "m",
                  Range::closed(0.0, 10.0),
                  "also advance targets nearer than this; 0 = pure perpendicular switching")
          .number("goal_tolerance", &G::goal_tolerance, "m", Range::closed(0.0, 10.0),
                  "the path ends once within this of its last point, for good (ROS goal "
                  "checkers); 0 = off: only by passing the last point")
          .choice("goal_mode", &G::goal_mode, {"end", "wait"},
                  "end: a reached goal ends the path for good (a finished navigation action); "
                  "wait: the robot stops there and drives on once the path has grown beyond "
                  "the tolerance (a new goal per received point)");
  return s;
}

void GiovanniParams::validate(const ParamSet& at) const {
  if (!(gains.h > 1.0))
    throw at.error("h", "must be > 1 (thesis (2.6)), got " + std::to_string(gains.h));
  if (!(gains.beta > 2.0 && gains.beta < gains.h + 1.0))
    throw at.error("beta", "must satisfy 2 < beta < h + 1 = " + std::to_string(gains.h + 1.0) +
                               " (thesis (2.6)), got " + std::to_string(gains.beta));
  if (!(speed > 0.0)) throw at.error("speed", "must be > 0");
}

void GiovanniParams::checkSpeed(const ParamSet& at, const ControllerContext& context) const {
  if (speed > context.limits.max_speed)
    throw at.error("speed", "out of range: must be in [0, " +
                                formatNumber(context.limits.max_speed) + "], got " +
                                formatNumber(speed) + " (the robot's max forward speed)");
}

std::vector<ParamSpec> giovanniParamSpecs() { return GiovanniParams::schema().specs(); }

GiovanniGains readGiovanniGains(const ParamSet& params) {
  return GiovanniParams::schema().from(params).gains;
}

void GiovanniController::configure(const ParamSet& params, const ControllerContext& context) {
  const GiovanniParams p = GiovanniParams::schema().from(params);
  p.checkSpeed(params, context);
  gains_ = p.gains;
  speed_ = p.speed;
  p.applyGoal(tracker_);
  if (context.path == nullptr || context.path->size() < 2)
    throw params.error("type", "controller needs a path of at least two points");
  path_ = *context.path;
}

void GiovanniController::reset(const Pose2&) { tracker_.setPath(path_); }

void GiovanniController::compute(const Observation& obs, ControlOutput& out) {
  tracker_.advance(obs.pose.position(), gains_.lookahead);
  out.cmd = tracker_.command(obs.pose, speed_, gains_);
}

ControllerInfo GiovanniController::info() {
  ControllerInfo i;
  i.type = "giovanni";
  i.description = "Indiveri path follower on the robot's known path at constant speed";
  i.params = giovanniParamSpecs();
  i.needs_path = true;
  i.create = [] { return std::make_unique<GiovanniController>(); };
  return i;
}

}  // namespace formsim
