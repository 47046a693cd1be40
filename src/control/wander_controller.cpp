#include "control/wander_controller.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace formsim {

const Schema<WanderParams>& WanderParams::schema() {
  using W = WanderParams;
  static const Schema<W> s =
      Schema<W>()
          .number("speed", &W::speed, "m/s", Range::closed(0.0, 10.0),
                  "forward speed while the way is clear, at most the robot's max forward speed")
          .number("max_turn_rate", &W::max_turn_rate, "rad/s", Range::closed(0.0, 100.0),
                  "bound of the random turn rate")
          .number("turn_period", &W::turn_period, "s", Range::above(0.0, 1e4),
                  "time between two draws of the turn rate")
          .choice("turn_distribution", &W::turn_distribution, {"uniform", "normal"},
                  "uniform: on [-max_turn_rate, max_turn_rate]; normal: mean 0, std "
                  "max_turn_rate / 2, clipped to that interval")
          .number("avoid_distance", &W::avoid_distance, "m", Range::closed(0.0, 100.0),
                  "laser: a return nearer than this in the front sector makes it turn away; "
                  "0 = ignore the laser")
          .number("stop_distance", &W::stop_distance, "m", Range::closed(0.0, 100.0),
                  "laser: a return nearer than this in the front sector stops forward motion")
          .number("front_sector", &W::front_sector, "deg", Range::above(0.0, 360.0),
                  "width of the sector around the laser's forward direction")
          .number("avoid_turn_rate", &W::avoid_turn_rate, "rad/s", Range::closed(0.0, 100.0),
                  "turn rate while avoiding, towards the side with more clearance");
  return s;
}

void WanderParams::validate(const ParamSet& at) const {
  if (stop_distance > avoid_distance)
    throw at.error("stop_distance",
                   "must be at most avoid_distance = " + formatNumber(avoid_distance) + ", got " +
                       formatNumber(stop_distance));
}

namespace {

// A wheel may turn no faster than the body allows: v + |omega| b/2 <= max_speed, with
// b/2 = max_speed / max_angular_speed. A command beyond it would be clipped by the drive, which
// bends the walk the controller means to drive.
void checkWheelLimit(const ParamSet& at, const BodyLimits& limits, const std::string& key, double v,
                     double omega) {
  const double wheel = v + std::abs(omega) * limits.max_speed / limits.max_angular_speed;
  if (wheel > limits.max_speed * (1.0 + 1e-12))
    throw at.error(key, "with speed " + formatNumber(v) + " m/s a wheel would need " +
                            formatNumber(wheel) + " m/s, more than the robot's " +
                            formatNumber(limits.max_speed) +
                            " m/s (speed + turn rate * wheel_separation / 2)");
}

}  // namespace

FrontClearance frontClearance(const LaserScan& scan, double sector) {
  FrontClearance c;
  c.nearest = std::numeric_limits<double>::infinity();
  double left_sum = 0.0, right_sum = 0.0;
  std::size_t left_n = 0, right_n = 0;
  for (std::size_t i = 0; i < scan.ranges.size(); ++i) {
    const double a = wrapAngle(scan.angle(i));
    if (std::abs(a) > 0.5 * sector) continue;
    const double r = scan.ranges[i];
    if (r < scan.range_max) c.nearest = std::min(c.nearest, r);
    if (a > 0.0) {
      left_sum += r;
      ++left_n;
    } else if (a < 0.0) {
      right_sum += r;
      ++right_n;
    }
  }
  const double left = left_n ? left_sum / static_cast<double>(left_n) : scan.range_max;
  const double right = right_n ? right_sum / static_cast<double>(right_n) : scan.range_max;
  c.left_freer = left >= right;
  return c;
}

Avoidance avoid(const FrontClearance& c, const WanderParams& p, const Avoidance& previous) {
  Avoidance a;
  a.active = c.nearest < p.avoid_distance;
  a.turn_left = previous.active ? previous.turn_left : c.left_freer;
  return a;
}

void WanderController::configure(const ParamSet& params, const ControllerContext& context) {
  params_ = WanderParams::schema().from(params);
  if (params_.speed > context.limits.max_speed)
    throw params.error(
        "speed", "out of range: must be in [0, " + formatNumber(context.limits.max_speed) +
                     "], got " + formatNumber(params_.speed) + " (the robot's max forward speed)");
  checkWheelLimit(params, context.limits, "max_turn_rate", params_.speed, params_.max_turn_rate);
  checkWheelLimit(params, context.limits, "avoid_turn_rate", params_.speed,
                  params_.avoid_turn_rate);
  seed_ = context.seed;
  // The draws follow control steps, not accumulated float time (integer ticks, no drift).
  steps_per_turn_ =
      static_cast<std::uint64_t>(std::max(1.0, std::round(params_.turn_period / context.period)));
}

void WanderController::reset(const Pose2&) {
  rng_.reseed(seed_);
  step_ = 0;
  turn_rate_ = 0.0;
  clearance_ = FrontClearance{std::numeric_limits<double>::infinity(), true};
  avoidance_ = Avoidance{};
}

double WanderController::drawTurnRate() {
  const double m = params_.max_turn_rate;
  if (params_.turn_distribution == "normal") return std::clamp(rng_.normal(0.0, 0.5 * m), -m, m);
  return rng_.uniform(-m, m);
}

void WanderController::compute(const Observation& obs, ControlOutput& out) {
  // The walk draws on its own schedule whether or not the robot is avoiding, so a scan never
  // shifts the random stream (with and without a laser the draws are the same).
  if (step_ % steps_per_turn_ == 0) turn_rate_ = drawTurnRate();
  ++step_;
  // Between scans (laser.every) the last one still describes the way ahead.
  if (obs.scan != nullptr)
    clearance_ = frontClearance(*obs.scan, params_.front_sector * std::numbers::pi / 180.0);
  avoidance_ = avoid(clearance_, params_, avoidance_);
  if (!avoidance_.active) {
    out.cmd = Twist{params_.speed, turn_rate_};
    return;
  }
  const double v = clearance_.nearest < params_.stop_distance ? 0.0 : params_.speed;
  out.cmd = Twist{v, avoidance_.turn_left ? params_.avoid_turn_rate : -params_.avoid_turn_rate};
}

ControllerInfo WanderController::info() {
  ControllerInfo i;
  i.type = "wander";
  i.description =
      "random walk on the wheel speeds that turns away from laser returns ahead (ARGoS "
      "foot-bot benchmark); never finishes";
  i.params = WanderParams::schema().specs();
  i.reads_laser = true;
  i.create = [] { return std::make_unique<WanderController>(); };
  return i;
}

}  // namespace formsim
