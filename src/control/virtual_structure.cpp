#include "control/virtual_structure.hpp"

#include <cmath>

namespace formsim {

PlaceReference placeReference(const PeerMotion& body, const Vec2& place) {
  const Vec2 at = body.pose.position() + rotate(place, body.pose.theta);
  const Vec2 vel = bodyPointVelocity(body, place);
  constexpr double kStanding = 1e-3;  // m/s
  const double speed = vel.norm();
  // A place moving backwards (a turn tighter than its lateral offset) is driven in reverse.
  double heading = body.pose.theta, v = 0.0;
  if (speed > kStanding) {
    v = vel.dot(body.pose.heading()) >= 0.0 ? speed : -speed;
    heading = v >= 0.0 ? std::atan2(vel.y(), vel.x()) : std::atan2(-vel.y(), -vel.x());
  }
  return {{at.x(), at.y(), heading}, v, body.omega};
}

void VirtualStructureParams::validate(const ParamSet& at) const {
  if (place.norm() <= 0.0) throw at.error("place", "[0, 0] is the leader's own place");
}

const Schema<VirtualStructureParams>& VirtualStructureParams::schema() {
  using P = VirtualStructureParams;
  using G = TrackingGains;
  static const Schema<P> s =
      Schema<P>()
          .vec2("place", &P::place, "m", kWorldCoordinate,
                "this robot's place in the body (the leader's frame): [along, left]")
          .number("k_x", {&P::gains, &G::k_x}, "1/s", Range::above(0.0, 50.0),
                  "tracking gain on the along-track error")
          .number("k_y", {&P::gains, &G::k_y}, "1/m^2", Range::above(0.0, 500.0),
                  "tracking gain on the cross-track error")
          .number("k_theta", {&P::gains, &G::k_theta}, "1/m", Range::above(0.0, 50.0),
                  "tracking gain on the heading error")
          .include(&P::common, FormationCommonParams::schema());
  return s;
}

void VirtualStructureController::configure(const ParamSet& params,
                                           const ControllerContext& context) {
  const VirtualStructureParams p = VirtualStructureParams::schema().from(params);
  if (context.leader.empty())
    throw params.error("type", "virtual_structure needs a leader (the body's pose)");
  configureCommon(p.common, params, context, {});
  place_ = p.place;
  gains_ = p.gains;
}

std::optional<Twist> VirtualStructureController::command(const Observation& obs,
                                                         ControlOutput& /*out*/) {
  const PeerTracker* leader = peer(leader_);
  if (!leader->known()) return std::nullopt;
  const PlaceReference ref = placeReference(motionOf(*leader, obs.tick), place_);
  return trackingCommand(obs.pose, ref.pose, ref.v, ref.omega, gains_);
}

std::optional<FormationGoal> VirtualStructureController::formationGoal() const {
  return FormationGoal{FormationGoal::Kind::kOffset, place_.norm(), band_, place_};
}

ControllerInfo VirtualStructureController::info() {
  ControllerInfo i;
  i.type = "virtual_structure";
  i.description = "holds a place in a rigid body that moves with its leader (Lewis & Tan 1997)";
  i.params = VirtualStructureParams::schema().specs();
  i.needs_leader = true;
  i.create = [] { return std::make_unique<VirtualStructureController>(); };
  return i;
}

}  // namespace formsim
