// `separation_separation`: the l-l law of Desai, Ostrowski & Kumar (IEEE T-RA 2001): the point
// at distance d ahead of the follower's axle keeps distance l1_target to its leader and
// l2_target to a second robot (`second`), by feedback linearisation at that point - the
// follower at the third corner of a triangle, the building block of wedges.
#pragma once

#include <string>

#include "control/formation_peers.hpp"

namespace formsim {

struct SeparationSeparationParams {
  std::string second;      ///< the second reference robot's name
  double l1_target = 1.0;  ///< m, to the leader
  double l2_target = 1.0;  ///< m, to the second robot
  double k1 = 1.0;         ///< 1/s
  double k2 = 1.0;         ///< 1/s
  /// |sin| of the angle between the two separations below which the law is singular (the three
  /// points in line); there the follower corrects l1 alone.
  double min_sine = 0.2;
  double d = 0.2;  ///< m
  FormationCommonParams common;

  static const Schema<SeparationSeparationParams>& schema();
};

class SeparationSeparationController : public FormationController {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  static ControllerInfo info();

 protected:
  std::optional<Twist> command(const Observation& obs, ControlOutput& out) override;

 private:
  std::string second_;
  SeparationSeparationGains gains_;
  double min_sine_ = 0.2;
  double d_ = 0.2;
};

}  // namespace formsim
