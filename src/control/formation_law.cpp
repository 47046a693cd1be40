#include "control/formation_law.hpp"

#include <algorithm>
#include <cmath>

namespace formsim {

namespace {
Vec2 unit(double angle) { return {std::cos(angle), std::sin(angle)}; }
Vec2 perp(const Vec2& a) { return {-a.y(), a.x()}; }
double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }
}  // namespace

Twist offAxisCommand(const Pose2& robot, double d, const Vec2& u) {
  const Vec2 h = robot.heading();
  return {u.dot(h), u.dot(perp(h)) / d};
}

Twist saturate(const Twist& t, double max_speed, double max_turn) {
  return {std::clamp(t.v, -max_speed, max_speed), std::clamp(t.omega, -max_turn, max_turn)};
}

SeparationBearing separationBearing(const Pose2& leader, const Vec2& p) {
  const Vec2 r = p - leader.position();
  return {r.norm(), wrapAngle(std::atan2(r.y(), r.x()) - leader.theta)};
}

Vec2 separationBearingVelocity(const PeerMotion& leader, const Vec2& p,
                               const SeparationBearingGains& g) {
  const SeparationBearing now = separationBearing(leader.pose, p);
  const double l_rate = g.k_l * (g.l_target - now.l);
  const double psi_rate = g.k_psi * wrapAngle(g.psi_target - now.psi);
  const Vec2 e = unit(leader.pose.theta + now.psi);
  return leader.v * leader.pose.heading() + l_rate * e +
         now.l * (leader.omega + psi_rate) * perp(e);
}

std::optional<Vec2> separationSeparationVelocity(const PeerMotion& first, const PeerMotion& second,
                                                 const Vec2& p, const SeparationSeparationGains& g,
                                                 double min_sine) {
  const Vec2 r1 = p - first.pose.position(), r2 = p - second.pose.position();
  const double l1 = r1.norm(), l2 = r2.norm();
  if (l1 <= 0.0 || l2 <= 0.0) return std::nullopt;
  const Vec2 n1 = r1 / l1, n2 = r2 / l2;
  const double det = cross(n1, n2);
  if (std::abs(det) < min_sine) return std::nullopt;
  const double b1 = g.k1 * (g.l1_target - l1) + n1.dot(first.v * first.pose.heading());
  const double b2 = g.k2 * (g.l2_target - l2) + n2.dot(second.v * second.pose.heading());
  // Cramer's rule on [n1^T; n2^T] u = [b1; b2].
  return Vec2((b1 * n2.y() - b2 * n1.y()) / det, (n1.x() * b2 - n2.x() * b1) / det);
}

Vec2 bodyPointVelocity(const PeerMotion& body, const Vec2& place) {
  const Vec2 arm = rotate(place, body.pose.theta);
  return body.v * body.pose.heading() + body.omega * perp(arm);
}

Twist trackingCommand(const Pose2& robot, const Pose2& reference, double v_r, double omega_r,
                      const TrackingGains& g) {
  const Vec2 e = rotate(reference.position() - robot.position(), -robot.theta);
  const double e_theta = wrapAngle(reference.theta - robot.theta);
  return {v_r * std::cos(e_theta) + g.k_x * e.x(),
          omega_r + v_r * (g.k_y * e.y() + g.k_theta * std::sin(e_theta))};
}

}  // namespace formsim
