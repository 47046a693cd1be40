// The baseline formation laws (issue 24) as pure functions, so each can be tested without a run:
// feedback linearisation of the unicycle at an off-axis point, the l-psi and l-l laws of Desai,
// Ostrowski & Kumar (IEEE T-RA 17(6), 2001), displacement-based consensus (Ren & Beard; Oh, Park
// & Ahn, Automatica 2015) and the unicycle tracking law a virtual-structure place is held with
// (Kanayama et al. 1990). docs/controllers.md gives the equations and their sources.
#pragma once

#include <optional>

#include "core/pose.hpp"

namespace formsim {

/// What a robot knows of another one's motion: its pose and its unicycle velocity.
struct PeerMotion {
  Pose2 pose;
  double v = 0.0;      ///< m/s
  double omega = 0.0;  ///< rad/s
};

/// The point at distance d ahead of the axle on the robot's heading.
inline Vec2 offAxisPoint(const Pose2& p, double d) { return p.position() + d * p.heading(); }

/// The unicycle command that moves the off-axis point at distance d > 0 with velocity u:
/// p' = [cos t, -d sin t; sin t, d cos t] [v, omega], inverted (the matrix's determinant is d).
Twist offAxisCommand(const Pose2& robot, double d, const Vec2& u);

/// Clips v to [-max_speed, max_speed] and omega to [-max_turn, max_turn].
Twist saturate(const Twist& t, double max_speed, double max_turn);

/// Separation l and bearing psi of a point seen from a leader: l = |p - p_L|, psi = the angle of
/// p - p_L from the leader's heading, counter-clockwise, in [-pi, pi) (pi: straight behind).
struct SeparationBearing {
  double l = 0.0;
  double psi = 0.0;
};
SeparationBearing separationBearing(const Pose2& leader, const Vec2& p);

struct SeparationBearingGains {
  double l_target = 1.0;    ///< m
  double psi_target = 3.1;  ///< rad
  double k_l = 1.0;         ///< 1/s
  double k_psi = 1.0;       ///< 1/s
};

/// l-psi: the velocity of the follower's off-axis point p that makes
/// l' = k_l (l_d - l) and psi' = k_psi (psi_d - psi), given the leader's motion:
/// p = p_L + l e(theta_L + psi), so p' = v_L e(theta_L) + l' e(phi) + l (omega_L + psi')
/// e(phi)^perp.
Vec2 separationBearingVelocity(const PeerMotion& leader, const Vec2& p,
                               const SeparationBearingGains& g);

struct SeparationSeparationGains {
  double l1_target = 1.0;  ///< m, to the first robot (the leader)
  double l2_target = 1.0;  ///< m, to the second robot
  double k1 = 1.0;         ///< 1/s
  double k2 = 1.0;         ///< 1/s
};

/// l-l: the velocity u of the follower's off-axis point p that makes l_i' = k_i (l_id - l_i) for
/// l_i = |p - p_i|: n_i . u = k_i (l_id - l_i) + n_i . p_i' with n_i the unit vector p_i -> p.
/// Empty when n_1 and n_2 are nearly parallel (|n_1 x n_2| < min_sine: the three points
/// collinear, where the law is singular).
std::optional<Vec2> separationSeparationVelocity(const PeerMotion& first, const PeerMotion& second,
                                                 const Vec2& p, const SeparationSeparationGains& g,
                                                 double min_sine);

/// The velocity of the point at `place` (body frame [along, left]) of a rigid body moving with
/// `body` (v along its heading, omega about its origin).
Vec2 bodyPointVelocity(const PeerMotion& body, const Vec2& place);

struct TrackingGains {
  double k_x = 1.0;      ///< 1/s, along-track
  double k_y = 4.0;      ///< 1/m^2, cross-track
  double k_theta = 2.0;  ///< 1/m, heading
};

/// Kanayama's unicycle tracking law for a reference pose moving with (v_r, omega_r): with the
/// error e = R(-theta)(p_r - p) and e_theta = theta_r - theta,
///   v = v_r cos e_theta + k_x e_x,  omega = omega_r + v_r (k_y e_y + k_theta sin e_theta).
Twist trackingCommand(const Pose2& robot, const Pose2& reference, double v_r, double omega_r,
                      const TrackingGains& g);

}  // namespace formsim
