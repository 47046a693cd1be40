#include "control/separation_separation.hpp"

namespace formsim {

const Schema<SeparationSeparationParams>& SeparationSeparationParams::schema() {
  using P = SeparationSeparationParams;
  static const Schema<P> s =
      Schema<P>()
          .choice("second", &P::second, {}, "the second robot whose distance is held")
          .required()
          .number("l1_target", &P::l1_target, "m", Range::above(0.0, 1000.0),
                  "distance l_1d from the leader's centre to the off-axis point")
          .number("l2_target", &P::l2_target, "m", Range::above(0.0, 1000.0),
                  "distance l_2d from the second robot's centre to the off-axis point")
          .number("k1", &P::k1, "1/s", Range::above(0.0, 50.0), "l_1' = k1 (l_1d - l_1)")
          .number("k2", &P::k2, "1/s", Range::above(0.0, 50.0), "l_2' = k2 (l_2d - l_2)")
          .number("min_sine", &P::min_sine, "", Range::above(0.0, 1.0),
                  "below this |sin| between the two separations the law is singular and only "
                  "l_1 is corrected")
          .number("d", &P::d, "m", Range::above(0.0, 5.0),
                  "off-axis distance of the controlled point ahead of the axle")
          .include(&P::common, FormationCommonParams::schema());
  return s;
}

void SeparationSeparationController::configure(const ParamSet& params,
                                               const ControllerContext& context) {
  const SeparationSeparationParams p = SeparationSeparationParams::schema().from(params);
  if (context.leader.empty()) throw params.error("type", "separation_separation needs a leader");
  std::vector<std::string> second = robotNames(params, "second", context, false);
  if (second.size() != 1) throw params.error("second", "names one robot, not several");
  if (second[0] == context.leader)
    throw params.error("second", "must differ from the leader '" + context.leader + "'");
  second_ = second[0];
  configureCommon(p.common, params, context, std::move(second));
  gains_ = {p.l1_target, p.l2_target, p.k1, p.k2};
  min_sine_ = p.min_sine;
  d_ = p.d;
}

std::optional<Twist> SeparationSeparationController::command(const Observation& obs,
                                                             ControlOutput& /*out*/) {
  const PeerTracker* first = peer(leader_);
  const PeerTracker* second = peer(second_);
  if (!first->known() || !second->known()) return std::nullopt;
  const PeerMotion m1 = motionOf(*first, obs.tick), m2 = motionOf(*second, obs.tick);
  const Vec2 p = offAxisPoint(obs.pose, d_);
  std::optional<Vec2> u = separationSeparationVelocity(m1, m2, p, gains_, min_sine_);
  if (!u) {
    // In line with both: hold l_1 alone, moving along n_1 as the l-l law would at the corner.
    const Vec2 r1 = p - m1.pose.position();
    const double l1 = std::max(r1.norm(), 1e-9);
    const Vec2 n1 = r1 / l1;
    u = (gains_.k1 * (gains_.l1_target - l1) + n1.dot(m1.v * m1.pose.heading())) * n1;
  }
  return offAxisCommand(obs.pose, d_, *u);
}

ControllerInfo SeparationSeparationController::info() {
  ControllerInfo i;
  i.type = "separation_separation";
  i.description = "l-l: keeps distances to its leader and a second robot (Desai et al. 2001)";
  i.params = SeparationSeparationParams::schema().specs();
  i.needs_leader = true;
  i.create = [] { return std::make_unique<SeparationSeparationController>(); };
  return i;
}

}  // namespace formsim
