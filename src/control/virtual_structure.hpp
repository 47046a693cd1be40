// `virtual_structure`: the virtual structure of Lewis & Tan (Autonomous Robots 4, 1997): the
// robots hold places (body-frame offsets) in one rigid body; the body's pose is the leader's
// broadcast pose (moved on to now at its estimated velocity), and each robot tracks its place -
// the point of the body and its direction of motion - with Kanayama's unicycle tracking law.
#pragma once

#include "control/formation_peers.hpp"

namespace formsim {

struct VirtualStructureParams {
  Vec2 place = Vec2(-1.0, 0.0);  ///< m, [along, left] in the body (the leader's frame)
  TrackingGains gains;
  FormationCommonParams common;

  void validate(const ParamSet& at) const;
  static const Schema<VirtualStructureParams>& schema();
};

/// The place's reference pose and velocity in a body moving with `body`: the point at `place`,
/// heading along its velocity (the body's heading while the body stands or the place's speed is
/// below 1 mm/s).
struct PlaceReference {
  Pose2 pose;
  double v = 0.0, omega = 0.0;
};
PlaceReference placeReference(const PeerMotion& body, const Vec2& place);

class VirtualStructureController : public FormationController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  std::optional<FormationGoal> formationGoal() const override;
  static ControllerInfo info();

 protected:
  std::optional<Twist> command(const Observation& obs, ControlOutput& out) override;

 private:
  Vec2 place_ = Vec2::Zero();
  TrackingGains gains_;
};

}  // namespace formsim
