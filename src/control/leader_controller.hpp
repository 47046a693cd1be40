// `leader`: the Giovanni path follower on the known path that also tells its followers what
// they need (thesis 3.1): each new target point ("path"), its position ("position") at a fixed
// rate, and "finish" once the path is done.
#pragma once

#include "control/announcer.hpp"
#include "control/giovanni_controller.hpp"

namespace formsim {

struct LeaderParams {
  GiovanniParams giovanni;
  AnnouncerParams announce;
  static const Schema<LeaderParams>& schema();
};

class LeaderController : public GiovanniController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  void compute(const Observation& obs, ControlOutput& out) override;

  static ControllerInfo info();

 private:
  Announcer announcer_;
};

}  // namespace formsim
