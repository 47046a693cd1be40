// A robot acts on its estimate only once it trusts it. Until its localizer is localized (the
// filter's own rule, PoseConfidence::localized) with a quiet recovery signal, and again from a
// detected kidnapping (the recovery signal at or above kidnap_signal) until it is, the gate
// drives the robot itself - stopped, rotating in place to gather scans, or exploring slowly
// away from laser returns - and its controller does not run. At the start a robot of a formation
// also waits for the others' localization, heard over the network (Simulation owns that part).
#pragma once

#include <cstdint>
#include <optional>
#include <string>

#include "core/params.hpp"
#include "core/pose.hpp"
#include "core/pose_confidence.hpp"
#include "core/schema.hpp"
#include "sensors/laser_scan.hpp"

namespace formsim {

struct LocalizationGateParams {
  /// What the robot does while it does not trust its estimate: "stop", "rotate" in place (as
  /// nav2 users do for global localization), or "explore": forward at explore_speed while the
  /// scan ahead is clear, turning in place away from returns.
  std::string until_localized = "rotate";
  double rotate_speed = 0.4;       ///< rad/s of rotate, and of explore's turns
  double explore_speed = 0.1;      ///< m/s
  double explore_clearance = 0.8;  ///< m: a return this near in the front 120 degrees turns it
  /// The recovery signal max(0, 1 - w_fast / w_slow) at or above which the robot counts as
  /// kidnapped (lost while acting): AMCL tracking in the lab stays <= 0.10, a kidnapping
  /// raises it to 0.28-0.66. Needs AMCL's recovery on.
  double kidnap_signal = 0.25;
  /// The signal must be below this for the estimate to be trusted (hysteresis under
  /// kidnap_signal): a wrong pose that explains the scans nearly as well as the right one (a
  /// room's mirror image) keeps the signal between the two, and the filter injecting.
  double trust_signal = 0.05;
  /// rad: rotate turns at least this much at the start, and again from a detected kidnapping,
  /// before it trusts anything - scans from
  /// every side, which a collapsed wrong belief explains unevenly (its signal rises) - as nav2
  /// users spin once for global localization.
  double min_turn = 6.283185307179586;
  /// m: an update that moves the estimate this far from where the odometry carried it also
  /// counts as a kidnapping: a filter that injects particles all along (its signal never quiet
  /// on a cluttered floor) can jump to a new mode without the signal ever crossing
  /// kidnap_signal, and a jump of metres is never tracking.
  double kidnap_jump = 1.0;
  bool watch_kidnapping = true;    ///< stop acting when the signal or a jump says kidnapped
  bool wait_for_formation = true;  ///< at the start, wait until every robot linked is ready

  void validate(const ParamSet& at) const;
  static const Schema<LocalizationGateParams>& schema();
};

/// Where a gated robot is. The values are what the `localized` series records.
enum class GateState : std::uint8_t {
  kActing = 0,               ///< the controller drives
  kLocalizing = 1,           ///< from the start until trusted
  kWaitingForFormation = 2,  ///< trusted, waiting for the formation's other robots
  kRelocalizing = 3,         ///< from a detected kidnapping until trusted again
};

class LocalizationGate {
 public:
  /// `trusted_updates`: filter updates in a row the estimate must be trusted (AMCL's
  /// localized_updates); `waits_for_formation`: whether the start waits for other robots.
  /// `period`: s between two command() calls (the tick), for rotate's turn at the start;
  /// `reach`: m from the body's centre to its farthest corner (what a turn in place sweeps);
  /// `mount`: the laser's pose on the body.
  LocalizationGate(const LocalizationGateParams& params, std::uint64_t trusted_updates,
                   bool waits_for_formation, double period, double reach, const Pose2& mount);

  /// After the localize phase: the localizer's confidence, whether it updated this tick and
  /// how far (m) that update moved the estimate from where the odometry carried it. True when
  /// the state changed.
  bool update(const PoseConfidence& confidence, bool updated, double jump);
  /// The formation is ready (every other robot heard): a waiting robot starts to act. True
  /// when the state changed.
  bool formationReady();

  GateState state() const { return state_; }
  bool acting() const { return state_ == GateState::kActing; }
  /// Trusted and not kidnapped: what the robot tells its formation.
  /// m a held robot backs out of a return in front of it, at kBackSpeed.
  static constexpr double kBackOut = 0.3, kBackSpeed = 0.1;
  bool ready() const {
    return state_ == GateState::kActing || state_ == GateState::kWaitingForFormation;
  }
  /// Whether the localizer should update on this tick's scan without motion: a stopped robot
  /// gets no motion-triggered updates (AMCL's update_min_d/a), so stop asks for them as nav2
  /// users call its request_nomotion_update.
  bool wantsUpdatesStanding() const { return !acting() && (standing_ || (!rotate_ && !explore_)); }
  /// Whether the gate reads every beam of the laser (explore; rotate reads what is cast).
  bool readsLaser() const { return explore_; }
  /// The command while not acting, from the latest scan (null before the first). A robot
  /// that would sweep a laser return by turning in place (it drove into a wall on a wrong
  /// estimate before the gate caught it) first backs out, at most kBackOut along the way it
  /// came (free: it was just there), then stands, AMCL updating without motion.
  Twist command(const LaserScan* scan);
  const LocalizationGateParams& params() const { return params_; }

 private:
  LocalizationGateParams params_;
  std::uint64_t trusted_updates_;
  bool waits_for_formation_;
  bool explore_, rotate_;
  GateState state_ = GateState::kLocalizing;
  std::uint64_t trusted_in_row_ = 0;
  double turned_ = 0.0;                      // rad rotate has turned at the start
  double period_ = 0.0;                      // s between two commands
  bool turning_ = false, turn_left_ = true;  // explore's turn in place and its side
  double reach_;
  Pose2 mount_;
  bool standing_ = false;  // too near something to turn: stands
  double backed_ = 0.0;    // m backed out since the gate last held the robot
  // The nearest laser return within what a turn in place sweeps, in the body frame; none: nullopt.
  std::optional<Vec2> inTheWay(const LaserScan& scan) const;
  // Trust starts over: its run of trusted updates and the turn it needs.
  void restartTrust() {
    trusted_in_row_ = 0;
    turned_ = 0.0;
  }
};

}  // namespace formsim
