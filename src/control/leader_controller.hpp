// `leader`: the Giovanni path follower on the known path that also tells its followers what
// they need (thesis 3.1): each new target point ("path"), its position ("position") at a fixed
// rate, and "finish" once the path is done.
#pragma once

#include "control/giovanni_controller.hpp"

namespace formsim {

class LeaderController : public GiovanniController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  void compute(const Observation& obs, ControlOutput& out) override;

  static ControllerInfo info();

 private:
  long position_every_ = 10;  // control steps between position messages
  long steps_ = 0;
  std::size_t announced_ = 0;  // path points sent so far
};

/// A "path" message for point `index` of a track.
Message pathMessage(const Vec2& p, std::size_t index);
/// A "position" message.
Message positionMessage(const Pose2& p);
/// Steps of `period_s` seconds at a control period, at least 1.
long stepsFor(double period_s, double control_period);

}  // namespace formsim
