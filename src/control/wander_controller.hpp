// `wander`: the random walk of the ARGoS foot-bot benchmark (forward at a constant speed, a
// new random turn rate every turn_period) that turns away from laser returns in its front
// sector. Needs no path and no leader; it never finishes, so a run lasts its duration.
#pragma once

#include <cstdint>
#include <string>

#include "control/controller.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"

namespace formsim {

struct WanderParams {
  double speed = 0.3;                         ///< m/s, forward speed while the way is clear
  double max_turn_rate = 1.0;                 ///< rad/s, bound of the random turn rate
  double turn_period = 1.0;                   ///< s between two draws of the turn rate (typical 1)
  std::string turn_distribution = "uniform";  ///< uniform on +-max, or normal(0, max/2) clipped
  double avoid_distance = 0.9;  ///< m from the laser: nearer returns in the sector make it turn
  double stop_distance = 0.5;   ///< m from the laser: nearer, it turns on the spot
  // A Volksbot's front corners lie 71 deg off the axis seen from the default mount, so a
  // narrower sector lets it graze walls it drives along; 180 deg / 0.9 m gave no contact in
  // 20-robot boxes (tests/integration/wander_test.cpp).
  double front_sector = 180.0;   ///< deg, the sector around the laser's forward direction
  double avoid_turn_rate = 1.5;  ///< rad/s, turn rate while avoiding

  /// stop_distance <= avoid_distance, naming the key.
  void validate(const ParamSet& at) const;
  static const Schema<WanderParams>& schema();
};

/// What a scan says about the way ahead: the nearest return in the front sector and on which
/// side there is more room.
struct FrontClearance {
  double nearest = 0.0;    ///< m, nearest return in the sector; +infinity when none
  bool left_freer = true;  ///< the left half of the sector has more clearance than the right
};

/// Looks at the beams of `scan` within +-sector/2 (rad) of the laser's forward direction.
/// Beams reading range_max (no return) count as clear; a side's clearance is the mean range
/// of its beams (ties go left).
FrontClearance frontClearance(const LaserScan& scan, double sector);

/// The avoidance decision: the twist while something is within avoid_distance, or nothing
/// (the random walk rules). `turn_left` is the direction kept from the previous avoiding step
/// (so it does not dither between two equal sides), chosen anew when avoidance begins.
struct Avoidance {
  bool active = false;
  bool turn_left = true;
};
Avoidance avoid(const FrontClearance& c, const WanderParams& p, const Avoidance& previous);

class WanderController : public Controller {
 public:
  void configure(const ParamSet& params, const ControllerContext& context) override;
  void reset(const Pose2& start) override;
  void compute(const Observation& obs, ControlOutput& out) override;
  bool finished() const override { return false; }

  static ControllerInfo info();

 private:
  double drawTurnRate();

  WanderParams params_;
  std::uint64_t seed_ = 0;
  std::uint64_t steps_per_turn_ = 1;  // control steps between two draws
  RandomStream rng_;
  std::uint64_t step_ = 0;
  double turn_rate_ = 0.0;
  FrontClearance clearance_;  // from the last scan; clear until one arrives
  Avoidance avoidance_;
};

}  // namespace formsim
