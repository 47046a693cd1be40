// `giovanni`: follows the robot's known path at a constant speed with Indiveri's law.
#pragma once

#include <string>

#include "control/controller.hpp"
#include "control/path_tracker.hpp"
#include "core/schema.hpp"

namespace formsim {

/// The parameters every Giovanni-based controller shares: the speed and the gains of (2.6).
struct GiovanniParams {
  double speed = 0.3;  ///< m/s, constant forward speed u (a typical Volksbot formation speed)
  GiovanniGains gains;
  /// m: the end-of-path model (control/path_tracker.hpp); 0 = off, the thesis's own rule.
  double goal_tolerance = 0.0;
  /// What reaching it means: "end" (the path is over for good) or "wait" (stop until it grows).
  std::string goal_mode = "end";

  /// (2.6): h > 1 and 2 < beta < h + 1, naming the key.
  void validate(const ParamSet& at) const;
  /// The speed must be positive and within the robot's forward limit.
  void checkSpeed(const ParamSet& at, const ControllerContext& context) const;
  /// Gives `tracker` the end-of-path model these parameters choose.
  void applyGoal(PathTracker& tracker) const {
    tracker.setGoalTolerance(goal_tolerance, goal_mode == "wait");
  }
  static const Schema<GiovanniParams>& schema();
};

/// The shared parameters as ParamSpecs (GiovanniParams::schema().specs()).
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
  double speed_ = GiovanniParams{}.speed;
  Path path_;
  PathTracker tracker_;
};

}  // namespace formsim
