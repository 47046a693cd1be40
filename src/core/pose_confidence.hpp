// How sure a localizer is of its pose estimate: what AMCL knows about its own belief at a filter
// update, as a plain value the simulation records, the metrics read and a controller may see.
// Here, below localization and control, so that a controller reads it without the filter.
#pragma once

#include <Eigen/Core>
#include <algorithm>
#include <cmath>
#include <cstdint>

namespace formsim {

struct PoseConfidence {
  /// Covariance of the estimate (x, y, yaw), m^2, m rad and rad^2: the heaviest cluster's.
  Eigen::Matrix3d covariance = Eigen::Matrix3d::Zero();
  /// Total particle weight of the heaviest cluster, in [0, 1]: 1 when the belief is one mode.
  double best_weight = 0.0;
  std::uint32_t clusters = 0;  ///< pose hypotheses (clusters of the weighted particles)
  /// How well the update's scan fits the estimate: the laser model's likelihood of the scan at
  /// the estimated pose, per beam (the geometric mean over the beams AMCL reads), in (0, 1] for
  /// the likelihood field (z_hit + z_rand / range for a beam exactly on a wall); with
  /// laser_beam_combination nav2_cube_sum it is that model's 1 + sum p^3 instead. A belief that
  /// collapsed onto a wrong pose is as narrow as a right one; its scans fit it worse.
  double fit = 0.0;
  /// Augmented MCL's max(0, 1 - w_fast / w_slow), in [0, 1): rises when the scans fit the belief
  /// worse than they used to (a kidnapping); 0 with recovery off.
  double recovery = 0.0;
  /// The localized rule (AmclParams::localized_*) has held for the last localized_updates
  /// filter updates in a row.
  bool localized = false;
  std::uint64_t updates = 0;  ///< filter updates so far; the fields above are of the last one

  /// m: the position's standard deviation along its worst direction, the square root of the
  /// largest eigenvalue of the x, y block (a bound on it holds whichever way the map is turned).
  double positionStd() const {
    const double a = covariance(0, 0), b = covariance(0, 1), d = covariance(1, 1);
    const double mid = 0.5 * (a + d), half = std::hypot(0.5 * (a - d), b);
    return std::sqrt(std::max(0.0, mid + half));
  }
  /// rad: the heading's standard deviation.
  double headingStd() const { return std::sqrt(std::max(0.0, covariance(2, 2))); }
};

}  // namespace formsim
