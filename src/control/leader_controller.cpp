#include "control/leader_controller.hpp"

#include <cmath>

namespace formsim {

void LeaderController::configure(const ParamSet& params, const ControllerContext& context) {
  GiovanniController::configure(params, context);
  announcer_.configure(params.number("position_period"), context.period);
}

void LeaderController::reset(const Pose2& start) {
  GiovanniController::reset(start);
  announcer_.reset();
}

void LeaderController::compute(const Observation& obs, ControlOutput& out) {
  GiovanniController::compute(obs, out);
  announcer_.announce(tracker_, obs.pose, finished(), out.outbox);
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
