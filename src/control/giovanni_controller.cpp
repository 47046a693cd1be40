#include "control/giovanni_controller.hpp"

namespace formsim {

std::vector<ParamSpec> giovanniParamSpecs() {
  return {
      // 0.3 m/s: a typical Volksbot formation speed; 0.8 m/s is the robots' navigation cap.
      ParamSpec::number("speed", 0.3, "m/s", "constant forward speed u", 0.0, 0.8),
      ParamSpec::number("h", 2.0, "", "Indiveri gain h, > 1 (2.6)", 1.0, 1e6),
      ParamSpec::number("beta", 2.5, "", "Indiveri gain beta, 2 < beta < h + 1 (2.6)", 2.0, 1e6),
      ParamSpec::number("e_min", 0.05, "m", "floor on e in (2.5), keeps c finite on the target",
                        1e-4, 10.0),
      ParamSpec::number("lookahead", 0.3, "m",
                        "also advance targets nearer than this; 0 = pure perpendicular switching",
                        0.0, 10.0),
  };
}

GiovanniGains readGiovanniGains(const ParamSet& params) {
  GiovanniGains g;
  g.h = params.number("h");
  g.beta = params.number("beta");
  g.min_distance = params.number("e_min");
  g.lookahead = params.number("lookahead");
  if (!(g.h > 1.0))
    throw params.error("h", "must be > 1 (thesis (2.6)), got " + std::to_string(g.h));
  if (!(g.beta > 2.0 && g.beta < g.h + 1.0))
    throw params.error("beta", "must satisfy 2 < beta < h + 1 = " + std::to_string(g.h + 1.0) +
                                   " (thesis (2.6)), got " + std::to_string(g.beta));
  if (!(params.number("speed") > 0.0)) throw params.error("speed", "must be > 0");
  return g;
}

void GiovanniController::configure(const ParamSet& params, const ControllerContext& context) {
  gains_ = readGiovanniGains(params);
  speed_ = params.number("speed");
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
