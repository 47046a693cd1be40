#include "robot/volksbot.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

WheelSpeeds wheelTargets(const Twist& cmd, const VolksbotParams& p) {
  const double half_b = 0.5 * p.wheel_separation;
  WheelSpeeds w{(cmd.v - cmd.omega * half_b) / p.wheel_radius,
                (cmd.v + cmd.omega * half_b) / p.wheel_radius};
  const double peak = std::max(std::abs(w.left), std::abs(w.right));
  if (peak > p.max_wheel_speed) {
    const double k = p.max_wheel_speed / peak;
    w.left *= k;
    w.right *= k;
  }
  return w;
}

WheelSpeeds limitAcceleration(const WheelSpeeds& target, const WheelSpeeds& current, double dt,
                              const VolksbotParams& p) {
  const double step = p.max_wheel_accel * dt;
  return {current.left + std::clamp(target.left - current.left, -step, step),
          current.right + std::clamp(target.right - current.right, -step, step)};
}

Twist trueBodyTwist(const WheelSpeeds& w, const VolksbotParams& p) {
  const double vl = w.left * p.trueLeftRadius();
  const double vr = w.right * p.trueRightRadius();
  return {0.5 * (vr + vl), (vr - vl) / p.trueSeparation()};
}

}  // namespace formsim
