#include "control/separation_bearing.hpp"

namespace formsim {

const Schema<SeparationBearingParams>& SeparationBearingParams::schema() {
  using P = SeparationBearingParams;
  static const Schema<P> s =
      Schema<P>()
          .number("l_target", &P::l_target, "m", Range::above(0.0, 1000.0),
                  "separation l_d: leader centre to the follower's off-axis point")
          .number("psi_target", &P::psi_target, "rad",
                  Range::closed(-std::numbers::pi, std::numbers::pi),
                  "bearing psi_d of that point from the leader's heading, counter-clockwise "
                  "(pi: straight behind)")
          .number("k_l", &P::k_l, "1/s", Range::above(0.0, 50.0),
                  "separation gain: l' = k_l (l_d - l)")
          .number("k_psi", &P::k_psi, "1/s", Range::above(0.0, 50.0),
                  "bearing gain: psi' = k_psi (psi_d - psi)")
          .number("d", &P::d, "m", Range::above(0.0, 5.0),
                  "off-axis distance of the controlled point ahead of the axle")
          .include(&P::common, FormationCommonParams::schema());
  return s;
}

void SeparationBearingController::configure(const ParamSet& params,
                                            const ControllerContext& context) {
  const SeparationBearingParams p = SeparationBearingParams::schema().from(params);
  if (context.leader.empty()) throw params.error("type", "separation_bearing needs a leader");
  configureCommon(p.common, params, context, {});
  gains_ = {p.l_target, p.psi_target, p.k_l, p.k_psi};
  d_ = p.d;
}

std::optional<Twist> SeparationBearingController::command(const Observation& obs,
                                                          ControlOutput& /*out*/) {
  const PeerTracker* leader = peer(leader_);
  if (!leader->known()) return std::nullopt;
  const PeerMotion m = motionOf(*leader, obs.tick);
  const Vec2 u = separationBearingVelocity(m, offAxisPoint(obs.pose, d_), gains_);
  return offAxisCommand(obs.pose, d_, u);
}

std::optional<FormationGoal> SeparationBearingController::formationGoal() const {
  // The metrics judge the axle's centre: with the follower on the leader's heading (a straight
  // run) it lies d behind the controlled point.
  const Vec2 place =
      gains_.l_target * Vec2(std::cos(gains_.psi_target), std::sin(gains_.psi_target)) -
      Vec2(d_, 0.0);
  return FormationGoal{FormationGoal::Kind::kOffset, place.norm(), band_, place};
}

ControllerInfo SeparationBearingController::info() {
  ControllerInfo i;
  i.type = "separation_bearing";
  i.description = "l-psi: keeps separation and bearing to its leader (Desai et al. 2001)";
  i.params = SeparationBearingParams::schema().specs();
  i.needs_leader = true;
  i.create = [] { return std::make_unique<SeparationBearingController>(); };
  return i;
}

}  // namespace formsim
