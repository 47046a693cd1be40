#include "control/consensus_controller.hpp"

namespace formsim {

Vec2 consensusVelocity(const Vec2& xi, const std::vector<Vec2>& neighbour_xi, double k,
                       const Vec2& w, const Vec2& pull) {
  Vec2 u = w + pull;
  for (const Vec2& x : neighbour_xi) u += k * (x - xi);
  return u;
}

const Schema<ConsensusParams>& ConsensusParams::schema() {
  using P = ConsensusParams;
  static const Schema<P> s =
      Schema<P>()
          .vec2("place", &P::place, "m", kWorldCoordinate,
                "r_i: this robot's place in the formation (world axes; relative to the leader's "
                "look-ahead point when the robot has a leader)")
          .choice("neighbours", &P::neighbours, {},
                  "the robots it hears (communication graph), e.g. \"r1, r3\"")
          .number("k", &P::k, "1/s", Range::above(0.0, 20.0),
                  "consensus gain on each neighbour's disagreement")
          .number("k_leader", &P::k_leader, "1/s", Range::above(0.0, 20.0),
                  "pull towards the leader (robots with a leader)")
          .number("d", &P::d, "m", Range::above(0.0, 5.0),
                  "look-ahead distance of the controlled point ahead of the axle")
          .include(&P::common, FormationCommonParams::schema());
  return s;
}

void ConsensusController::configure(const ParamSet& params, const ControllerContext& context) {
  const ConsensusParams p = ConsensusParams::schema().from(params);
  std::vector<std::string> names = robotNames(params, "neighbours", context, true);
  if (names.empty() && context.leader.empty())
    throw params.error("neighbours", "a consensus robot needs neighbours or a leader");
  neighbours_.clear();
  for (const std::string& n : names) neighbours_.push_back({n});
  configureCommon(p.common, params, context, std::move(names));
  place_ = p.place;
  k_ = p.k;
  k_leader_ = p.k_leader;
  d_ = p.d;
  xi_scratch_.reserve(neighbours_.size());
}

void ConsensusController::reset(const Pose2& start) {
  FormationController::reset(start);
  for (Neighbour& n : neighbours_) n = Neighbour{n.name};
}

void ConsensusController::receive(const Message& m) {
  if (m.topic != kTopicConsensus || m.data.size() < 4) return;
  for (Neighbour& n : neighbours_)
    if (n.name == m.from && (!n.known || m.sent_tick > n.sent_tick))
      n = {n.name, true, m.sent_tick, Vec2(m.data[0], m.data[1]), Vec2(m.data[2], m.data[3])};
}

std::optional<Twist> ConsensusController::command(const Observation& obs, ControlOutput& out) {
  const Vec2 xi = offAxisPoint(obs.pose, d_) - place_;
  // The reference velocity: the leader's (its look-ahead point's), or the mean of what the
  // neighbours pass on, so that every robot with a path to a pinned one learns it.
  Vec2 w = Vec2::Zero(), pull = Vec2::Zero();
  bool pinned = false;
  if (!leader_.empty()) {
    const PeerTracker* leader = peer(leader_);
    if (leader->known()) {
      const PeerMotion m = motionOf(*leader, obs.tick);
      w = bodyPointVelocity(m, Vec2(d_, 0.0));
      pull = k_leader_ * (offAxisPoint(m.pose, d_) - xi);
      pinned = true;
    }
  }
  xi_scratch_.clear();
  Vec2 w_sum = Vec2::Zero();
  for (const Neighbour& n : neighbours_) {
    if (!n.known) continue;
    const double age = static_cast<double>(obs.tick - n.sent_tick) * tick_period_;
    xi_scratch_.push_back(extrapolate_ ? Vec2(n.xi + age * n.w) : n.xi);
    w_sum += n.w;
  }
  if (!pinned && !xi_scratch_.empty()) w = w_sum / static_cast<double>(xi_scratch_.size());
  if (broadcastStep())
    out.outbox.push_back({kTopicConsensus, "", 0, 0, {xi.x(), xi.y(), w.x(), w.y()}});
  if (!pinned && xi_scratch_.empty()) return std::nullopt;
  return offAxisCommand(obs.pose, d_, consensusVelocity(xi, xi_scratch_, k_, w, pull));
}

ControllerInfo ConsensusController::info() {
  ControllerInfo i;
  i.type = "consensus";
  i.description =
      "displacement-based consensus over a communication graph (Ren & Beard; Oh et al. 2015)";
  i.params = ConsensusParams::schema().specs();
  i.create = [] { return std::make_unique<ConsensusController>(); };
  return i;
}

}  // namespace formsim
