#include "control/leader_controller.hpp"

#include <cmath>

namespace formsim {

const Schema<LeaderParams>& LeaderParams::schema() {
  static const Schema<LeaderParams> s =
      Schema<LeaderParams>()
          .include(&LeaderParams::giovanni, GiovanniParams::schema())
          .include(&LeaderParams::announce, AnnouncerParams::schema());
  return s;
}

void LeaderController::configure(const ParamSet& params, const ControllerContext& context) {
  GiovanniController::configure(params, context);
  announcer_.configure(LeaderParams::schema().from(params).announce.position_period,
                       context.period);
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
  i.params = LeaderParams::schema().specs();
  i.needs_path = true;
  i.create = [] { return std::make_unique<LeaderController>(); };
  return i;
}

}  // namespace formsim
