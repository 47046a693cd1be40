// `separation_bearing`: the l-psi leader-follower law of Desai, Ostrowski & Kumar (IEEE T-RA
// 2001): the point at distance d ahead of the follower's axle keeps separation l_target and
// bearing psi_target from its leader, by feedback linearisation at that point. The leader's
// pose comes from its broadcasts, its velocity is estimated from successive ones.
#pragma once

#include <numbers>

#include "control/formation_peers.hpp"

namespace formsim {

struct SeparationBearingParams {
  double l_target = 1.0;                 ///< m, leader centre to the follower's off-axis point
  double psi_target = std::numbers::pi;  ///< rad, from the leader's heading (pi: behind)
  double k_l = 1.0;                      ///< 1/s
  double k_psi = 1.0;                    ///< 1/s
  double d = 0.2;                        ///< m, off-axis distance ahead of the axle
  FormationCommonParams common;

  static const Schema<SeparationBearingParams>& schema();
};

class SeparationBearingController : public FormationController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  std::optional<FormationGoal> formationGoal() const override;
  static ControllerInfo info();

 protected:
  std::optional<Twist> command(const Observation& obs, ControlOutput& out) override;

 private:
  SeparationBearingGains gains_;
  double d_ = 0.2;
};

}  // namespace formsim
