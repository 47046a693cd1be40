// Odometry motion model: sample_motion_model_odometry (Thrun, Burgard, Fox, "Probabilistic
// Robotics", table 5.6) as nav2_amcl's DifferentialMotionModel applies it.
#pragma once

#include <span>

#include "core/pose.hpp"
#include "core/random.hpp"

namespace formsim {

struct Particle {
  Pose2 pose;
  double weight = 0.0;
};

/// The odometry step between two odometry poses, decomposed into rot1, trans, rot2.
struct OdometryStep {
  double rot1 = 0.0;   ///< rad, turn towards the direction of travel
  double trans = 0.0;  ///< m
  double rot2 = 0.0;   ///< rad, remaining turn
  /// |rot1| and |rot2| folded so that driving backwards counts like forwards (nav2): the
  /// distance of the angle to 0 or to pi, whichever is nearer.
  double rot1_noise = 0.0;
  double rot2_noise = 0.0;

  /// rot1 is 0 when the translation is below 1 cm (nav2), since atan2 of a tiny displacement is
  /// noise: a rotation in place then goes entirely into rot2.
  static OdometryStep between(const Pose2& old_odom, const Pose2& new_odom);
};

/// alpha1..alpha4 are VARIANCE coefficients, as in nav2's differential model:
///   std(rot1)  = sqrt(alpha1 rot1^2 + alpha2 trans^2)
///   std(trans) = sqrt(alpha3 trans^2 + alpha4 (rot1^2 + rot2^2))
///   std(rot2)  = sqrt(alpha1 rot2^2 + alpha2 trans^2)
/// with rot1, rot2 the folded values (rot*_noise).
struct DifferentialMotionModel {
  double alpha1 = 0.2;  ///< rotation noise from rotation, rad^2/rad^2
  double alpha2 = 0.2;  ///< rotation noise from translation, rad^2/m^2
  double alpha3 = 0.2;  ///< translation noise from translation, m^2/m^2
  double alpha4 = 0.2;  ///< translation noise from rotation, m^2/rad^2

  /// Moves every particle by a noisy sample of the step (three normals per particle).
  void apply(std::span<Particle> particles, const OdometryStep& step, RandomStream& rng) const;
  /// One sample, for tests.
  Pose2 sample(const Pose2& pose, const OdometryStep& step, RandomStream& rng) const;
};

}  // namespace formsim
