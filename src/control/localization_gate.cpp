#include "control/localization_gate.hpp"

#include <cmath>
#include <numbers>

#include "control/wander_controller.hpp"

namespace formsim {

const Schema<LocalizationGateParams>& LocalizationGateParams::schema() {
  using G = LocalizationGateParams;
  static const Schema<G> s =
      Schema<G>()
          .choice("until_localized", &G::until_localized, {"stop", "rotate", "explore"},
                  "while the estimate is not trusted: stop, rotate in place, or explore slowly "
                  "away from laser returns (the controller does not run)")
          .required()
          .number("rotate_speed", &G::rotate_speed, "rad/s", Range::above(0.0, 100.0),
                  "turn rate of rotate and of explore's turns")
          .number("explore_speed", &G::explore_speed, "m/s", Range::above(0.0, 10.0),
                  "explore: forward speed while the way ahead is clear")
          .number("explore_clearance", &G::explore_clearance, "m", Range::above(0.0, 100.0),
                  "explore: a laser return this near in the front 120 degrees turns the robot")
          .number("kidnap_signal", &G::kidnap_signal, "", Range::above(0.0, 1.0),
                  "AMCL's recovery signal 1 - w_fast/w_slow at or above which a robot that "
                  "acts counts as kidnapped and stops acting until trusted again")
          .number("trust_signal", &G::trust_signal, "", Range::closed(0.0, 1.0),
                  "the recovery signal must be below this for the estimate to be trusted "
                  "(at most kidnap_signal)")
          .number("min_turn", &G::min_turn, "rad", Range::closed(0.0, 1e4),
                  "rotate: the least turn at the start before the estimate is trusted")
          .number("kidnap_jump", &G::kidnap_jump, "m", Range::above(0.0, 1e4),
                  "an update that moves the estimate this far from the odometry's motion "
                  "counts as a kidnapping")
          .boolean("watch_kidnapping", &G::watch_kidnapping,
                   "stop acting when the recovery signal or a jump says kidnapped (needs AMCL's "
                   "recovery)")
          .boolean("wait_for_formation", &G::wait_for_formation,
                   "at the start, act only once every robot linked to this one is localized");
  return s;
}

void LocalizationGateParams::validate(const ParamSet& at) const {
  if (trust_signal > kidnap_signal)
    throw at.error("trust_signal",
                   "must be at most kidnap_signal = " + formatNumber(kidnap_signal) + ", got " +
                       formatNumber(trust_signal) +
                       " (a robot would count as kidnapped while trusted)");
}

LocalizationGate::LocalizationGate(const LocalizationGateParams& params,
                                   std::uint64_t trusted_updates, bool waits_for_formation,
                                   double period, double reach, const Pose2& mount)
    : params_(params),
      trusted_updates_(trusted_updates),
      waits_for_formation_(waits_for_formation),
      explore_(params.until_localized == "explore"),
      rotate_(params.until_localized == "rotate"),
      period_(period),
      reach_(reach),
      mount_(mount) {}

std::optional<Vec2> LocalizationGate::inTheWay(const LaserScan& scan) const {
  // Returns within the swept circle plus a margin; beams not cast read NaN and are skipped. One
  // or two are a laser's spurious short readings (short_prob); a wall that near is many beams.
  constexpr int kBeams = 3;
  const double r = reach_ + 0.05;
  std::optional<Vec2> nearest;
  int near = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double d = scan.ranges[i];
    if (!(d < scan.range_max) || d > r + std::hypot(mount_.x, mount_.y)) continue;
    const double a = mount_.theta + scan.angle(i);
    const Vec2 p = mount_.position() + Vec2(d * std::cos(a), d * std::sin(a));
    if (p.norm() >= r) continue;
    ++near;
    if (!nearest || p.norm() < nearest->norm()) nearest = p;
  }
  return near >= kBeams ? nearest : std::nullopt;
}

bool LocalizationGate::update(const PoseConfidence& c, bool updated, double jump) {
  if (!updated) return false;
  const GateState before = state_;
  // A jump while localizing is the filter converging, not a kidnapping.
  const bool jumped = state_ == GateState::kActing && jump >= params_.kidnap_jump;
  const bool kidnapped =
      params_.watch_kidnapping && (c.recovery >= params_.kidnap_signal || jumped);
  if (kidnapped) {
    restartTrust();
    backed_ = 0.0;
    if (state_ == GateState::kActing) state_ = GateState::kRelocalizing;
    // Lost again before the formation started: back to localizing like the others.
    if (state_ == GateState::kWaitingForFormation) state_ = GateState::kLocalizing;
    return state_ != before;
  }
  // Trust needs one belief over the whole turn: a jump while not acting (the filter moving to
  // another mode) starts the turn and the count again.
  if (state_ != GateState::kActing && jump >= params_.kidnap_jump) {
    restartTrust();
    return false;
  }
  // The rule's own window may predate a kidnapping (a collapsed cloud stays narrow): the gate
  // counts its own run of trusted updates.
  const bool quiet = !params_.watch_kidnapping || c.recovery < params_.trust_signal;
  trusted_in_row_ = c.localized && quiet ? trusted_in_row_ + 1 : 0;
  if (trusted_in_row_ < trusted_updates_) return false;
  if (state_ != GateState::kActing && rotate_ && turned_ < params_.min_turn) return false;
  if (state_ == GateState::kLocalizing)
    state_ = waits_for_formation_ ? GateState::kWaitingForFormation : GateState::kActing;
  else if (state_ == GateState::kRelocalizing)
    state_ = GateState::kActing;
  return state_ != before;
}

bool LocalizationGate::formationReady() {
  if (state_ != GateState::kWaitingForFormation) return false;
  state_ = GateState::kActing;
  return true;
}

Twist LocalizationGate::command(const LaserScan* scan) {
  // Waiting for the formation: the robot is localized and stands.
  if (state_ == GateState::kWaitingForFormation || (!rotate_ && !explore_)) return {};
  const std::optional<Vec2> block = scan ? inTheWay(*scan) : std::nullopt;
  standing_ = false;
  if (block) {
    if (block->x() > 0.0 && backed_ < kBackOut) {
      backed_ += kBackSpeed * period_;
      return {-kBackSpeed, 0.0};
    }
    standing_ = true;
    return {};
  }
  if (rotate_) {
    if (state_ != GateState::kWaitingForFormation) turned_ += params_.rotate_speed * period_;
    return {0.0, params_.rotate_speed};
  }
  if (scan == nullptr || scan->ranges.empty())
    return turning_ ? Twist{0.0, turn_left_ ? params_.rotate_speed : -params_.rotate_speed}
                    : Twist{};
  const FrontClearance c = frontClearance(*scan, 2.0 * std::numbers::pi / 3.0);
  // Hysteresis: a turn keeps its side until the way is clear, so it does not dither.
  if (c.nearest < params_.explore_clearance) {
    if (!turning_) turn_left_ = c.left_freer;
    turning_ = true;
    return {0.0, turn_left_ ? params_.rotate_speed : -params_.rotate_speed};
  }
  turning_ = false;
  return {params_.explore_speed, 0.0};
}

}  // namespace formsim
