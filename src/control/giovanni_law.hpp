// Indiveri's path-following law ("Giovanni controller"), thesis (2.2)-(2.6) with the corrections
// of the reading notes, as pure functions. Signs are derived in the frame of the current target
// point, x along the path segment that ends at the target:
//   e     = |robot -> target|
//   theta = atan2(-y, -x)          direction from robot to target, relative to the segment
//   alpha = theta - phi            phi = robot heading relative to the segment
// so that, with omega = u*c, e' = -u cos(alpha), alpha' = -u (c - sin(alpha)/e),
// theta' = u sin(alpha)/e, and V = (alpha^2 + h theta^2)/2 has V' = -u beta alpha^2 / e <= 0.
#pragma once

#include "core/pose.hpp"

namespace formsim {

struct GiovanniGains {
  double h = 2.0;     ///< heading-to-line gain, > 1 (2.6)
  double beta = 2.5;  ///< alignment gain, 2 < beta < h + 1 (2.6)
  /// e below this (m) is clamped, so c stays finite when the robot sits on the target.
  double min_distance = 0.05;
  /// m: the target also advances while it is nearer than this. 0 is the thesis's pure
  /// perpendicular switching; with dense points (0.15 m in curves) the angle to so near a target
  /// is so sensitive to lateral offset that rate-limited wheels fall into loops.
  double lookahead = 0.3;
};

struct PolarError {
  double e = 0.0;      ///< m
  double alpha = 0.0;  ///< rad, wrapped to [-pi, pi)
  double theta = 0.0;  ///< rad, wrapped to [-pi, pi)
};

/// (2.2) in the target frame: `segment_heading` is the heading of the segment ending at target.
PolarError polarError(const Pose2& robot, const Vec2& target, double segment_heading);

/// (2.5) corrected: c = sin(a)/e + h (theta/e) (sin(a)/a) + beta a/e, curvature in 1/m.
double giovanniCurvature(const PolarError& err, const GiovanniGains& gains);

/// True when the gains satisfy (2.6).
inline bool gainsValid(const GiovanniGains& g) {
  return g.h > 1.0 && g.beta > 2.0 && g.beta < g.h + 1.0;
}

}  // namespace formsim
