// Wheel encoders and dead reckoning.
#pragma once

#include <cstdint>

#include "core/pose.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"
#include "robot/volksbot.hpp"

namespace formsim {

struct EncoderParams {
  // JMUWRobotics/volksbot VMC driver: 36,271 ticks per wheel revolution (about 462 per cm).
  double ticks_per_rev = 36271.0;
  /// Random per-wheel noise: standard deviation as a fraction of each increment (0.01 = 1 %).
  double noise = 0.0;
  /// Probability per tick that a wheel slips; a slipping wheel turns without moving the robot
  /// by `slip_fraction` of its increment (the encoder counts the full turn).
  double slip_probability = 0.0;
  double slip_fraction = 0.2;

  static const Schema<EncoderParams>& schema() {
    using E = EncoderParams;
    static const Schema<E> s =
        Schema<E>()
            .number("ticks_per_rev", &E::ticks_per_rev, "", Range::closed(1.0, 1e9),
                    "encoder ticks per wheel revolution")
            .number("noise", &E::noise, "", Range::closed(0.0, 1.0),
                    "per-wheel noise std as a fraction of each increment")
            .number("slip_probability", &E::slip_probability, "", Range::closed(0.0, 1.0),
                    "probability per tick that a wheel slips")
            .number("slip_fraction", &E::slip_fraction, "", Range::closed(0.0, 1.0),
                    "fraction of a slipping wheel's increment lost to the ground");
    return s;
  }
};

/// Quantised, noisy wheel encoders. Counts are integers, like the real counter registers.
class WheelEncoders {
 public:
  WheelEncoders() = default;
  WheelEncoders(const EncoderParams& p, std::uint64_t seed) : params_(p), rng_(seed) {}

  /// Feeds the true wheel rotation of one tick (rad). Returns the fraction of each wheel's
  /// rotation that moved the ground (1 - slip), for the drive model.
  struct Slip {
    double left = 1.0;
    double right = 1.0;
  };
  Slip turn(double left_rad, double right_rad);

  std::int64_t leftCount() const { return left_count_; }
  std::int64_t rightCount() const { return right_count_; }
  const EncoderParams& params() const { return params_; }

 private:
  double feed(double rad, double& angle, std::int64_t& count);

  EncoderParams params_;
  RandomStream rng_;
  double left_angle_ = 0.0, right_angle_ = 0.0;  // measured angle incl. noise, rad
  std::int64_t left_count_ = 0, right_count_ = 0;
};

/// Dead reckoning from encoder counts with the nominal geometry: (2.9) with
/// dtheta = (dd_r - dd_l) / b and the midpoint integration (2.10).
class Odometry {
 public:
  Odometry() = default;
  Odometry(const VolksbotParams& nominal, double ticks_per_rev, const Pose2& start)
      : radius_(nominal.wheel_radius),
        separation_(nominal.wheel_separation),
        ticks_per_rev_(ticks_per_rev),
        pose_(start) {}

  /// Integrates the counts since the previous update.
  void update(std::int64_t left_count, std::int64_t right_count);
  const Pose2& pose() const { return pose_; }
  void setPose(const Pose2& p) { pose_ = p; }
  double distance() const { return distance_; }

 private:
  double radius_ = 0.125, separation_ = 0.44, ticks_per_rev_ = 36271.0;
  Pose2 pose_;
  std::int64_t last_left_ = 0, last_right_ = 0;
  double distance_ = 0.0;
};

/// One (2.9)/(2.10) step: wheel displacements (m) to the new pose.
Pose2 integrateWheelStep(const Pose2& p, double dd_left, double dd_right, double separation);

}  // namespace formsim
