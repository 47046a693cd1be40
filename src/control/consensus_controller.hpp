// `consensus`: displacement-based consensus formation (Ren & Beard; Oh, Park & Ahn, Automatica
// 2015, section 4). Each robot's look-ahead point p_i (d ahead of its axle) has a place r_i in
// a formation fixed in the world's orientation; the robots agree on the formation's origin
// xi = p_i - r_i over a communication graph (`neighbours`), whose messages go through the
// simulated network. A robot with a `leader` is pinned to it: the leader's look-ahead point is
// the origin, and its velocity is fed forward down the graph so the formation moves with it.
#pragma once

#include <string>
#include <vector>

#include "control/formation_peers.hpp"

namespace formsim {

inline constexpr const char* kTopicConsensus = "consensus";  ///< data: [xi_x, xi_y, vx, vy]

struct ConsensusParams {
  Vec2 place = Vec2::Zero();  ///< m, r_i: this robot's place in the formation, world axes
  std::string neighbours;     ///< robots this one hears, "a, b"
  double k = 0.5;             ///< 1/s, consensus gain per neighbour
  double k_leader = 0.5;      ///< 1/s, pull towards the leader (pinned robots)
  double d = 0.2;             ///< m
  FormationCommonParams common;

  static const Schema<ConsensusParams>& schema();
};

/// u_i = w_i + k sum_j (xi_j - xi_i) + k_leader b_i (xi_L - xi_i): the consensus velocity of
/// the look-ahead point. `w` is the fed-forward reference velocity, `pull` k_leader b_i
/// (xi_L - xi_i), zero for a robot without a leader.
Vec2 consensusVelocity(const Vec2& xi, const std::vector<Vec2>& neighbour_xi, double k,
                       const Vec2& w, const Vec2& pull);

class ConsensusController : public FormationController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  static ControllerInfo info();

 protected:
  std::optional<Twist> command(const Observation& obs, ControlOutput& out) override;
  void receive(const Message& m) override;

 private:
  struct Neighbour {
    std::string name;
    bool known = false;
    std::uint64_t sent_tick = 0;
    Vec2 xi = Vec2::Zero(), w = Vec2::Zero();
  };
  Vec2 place_ = Vec2::Zero();
  double k_ = 0.5, k_leader_ = 0.5, d_ = 0.2;
  std::vector<Neighbour> neighbours_;
  std::vector<Vec2> xi_scratch_;  // the neighbours' origins at this step
};

}  // namespace formsim
