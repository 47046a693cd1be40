// `giovanni`: follows the robot's known path at a constant speed with Indiveri's law.
#pragma once

#include "control/controller.hpp"
#include "control/path_tracker.hpp"

namespace formsim {

/// The parameters every Giovanni-based controller shares (speed, h, beta), with their checks.
std::vector<ParamSpec> giovanniParamSpecs();
/// Reads and checks (2.6) on the shared parameters.
GiovanniGains readGiovanniGains(const ParamSet& params);

class GiovanniController : public Controller {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  void compute(const Observation& obs, ControlOutput& out) override;
  bool finished() const override { return tracker_.passedEnd(); }

  static ControllerInfo info();

 protected:
  GiovanniGains gains_;
  double speed_ = 0.3;
  Path path_;
  PathTracker tracker_;
};

}  // namespace formsim
