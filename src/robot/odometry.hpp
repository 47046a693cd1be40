// Wheel encoders and dead reckoning.
#pragma once

#include <cstdint>
#include <limits>

#include "core/pose.hpp"
#include "core/random.hpp"
#include "core/schema.hpp"
#include "robot/volksbot.hpp"

namespace formsim {

// Encoder noise and slip are specified per distance of wheel travel, not per tick, so that the
// robot's physics does not depend on physics.rate: the odometry's random drift over a path is
// the same at 50 and at 400 Hz (issue 10). A wheel's travel is its rotation times its true radius.
struct EncoderParams {
  // JMUWRobotics/volksbot VMC driver: 36,271 ticks per wheel revolution (about 462 per cm).
  double ticks_per_rev = 36271.0;
  /// Random per-wheel noise as a random walk in distance: the measured travel of an increment ds
  /// errs by N(0, noise_density^2 |ds|), so over a travel D the error's std is
  /// noise_density * sqrt(D) at any tick rate. The old per-tick fraction n at 100 Hz and 0.3 m/s
  /// (ds = 3 mm a tick) is noise_density = n * sqrt(0.003 m): 1 % is 5.5e-4 m/sqrt(m).
  double noise_density = 0.0;
  /// Slips per metre of wheel travel, a Poisson process in distance. A slip lasts `slip_length`
  /// of wheel travel, during which the ground moves (1 - slip_fraction) of the wheel's travel
  /// (the encoder counts the full turn). The old per-tick probability p at 100 Hz and 0.3 m/s is
  /// slip_rate = p / 0.003 m with slip_length = 0.003 m (same mean and variance of the loss).
  double slip_rate = 0.0;
  double slip_length = 0.003;
  double slip_fraction = 0.2;

  static const Schema<EncoderParams>& schema() {
    using E = EncoderParams;
    static const Schema<E> s =
        Schema<E>()
            .number("ticks_per_rev", &E::ticks_per_rev, "", Range::closed(1.0, 1e9),
                    "encoder ticks per wheel revolution")
            .number("noise_density", &E::noise_density, "m/sqrt(m)", Range::closed(0.0, 1.0),
                    "per-wheel travel noise std per sqrt(metre) of wheel travel")
            .number("slip_rate", &E::slip_rate, "1/m", Range::closed(0.0, 1e4),
                    "slips per metre of wheel travel (Poisson in distance)")
            .number("slip_length", &E::slip_length, "m", Range::closed(1e-6, 10.0),
                    "wheel travel one slip lasts")
            .number("slip_fraction", &E::slip_fraction, "", Range::closed(0.0, 1.0),
                    "fraction of a slipping wheel's travel lost to the ground");
    return s;
  }

  /// Keys of the per-tick model that issue 10 replaced, with what replaces them: a scenario that
  /// still uses one is refused with this text rather than silently read with other units.
  struct Retired {
    const char* key;
    const char* use;
  };
  static constexpr Retired kRetired[] = {
      {"noise",
       "noise_density (m/sqrt(m), per distance; 1 % per tick at 100 Hz and 0.3 m/s "
       "is 5.5e-4)"},
      {"slip_probability",
       "slip_rate (1/m, per distance) and slip_length (m); 0.001 per tick "
       "at 100 Hz and 0.3 m/s is slip_rate 0.33 with slip_length 0.003"},
  };
};

/// Quantised, noisy wheel encoders. Counts are integers, like the real counter registers.
class WheelEncoders {
 public:
  WheelEncoders() = default;
  /// `left_radius` and `right_radius` are the true wheel radii (m): they turn rotation into the
  /// travel the noise and slip are specified per.
  WheelEncoders(const EncoderParams& p, double left_radius, double right_radius,
                std::uint64_t seed);

  /// Feeds the true wheel rotation of one tick (rad). Returns the fraction of each wheel's
  /// rotation that moved the ground (1 - slip), for the drive model.
  struct Slip {
    double left = 1.0;
    double right = 1.0;
  };
  Slip turn(double left_rad, double right_rad);

  std::int64_t leftCount() const { return left_.count; }
  std::int64_t rightCount() const { return right_.count; }
  const EncoderParams& params() const { return params_; }

 private:
  // One wheel: its radius, measured angle and count, and where it is in the slip process.
  struct Wheel {
    double radius = 0.125;
    double angle = 0.0;  // measured angle incl. noise, rad
    std::int64_t count = 0;
    double to_next_slip = std::numeric_limits<double>::infinity();  // m until the next slip
    double slipping = 0.0;  // m of travel left in the current slip
  };
  double feed(double rad, Wheel& w);
  double exponentialTravel();

  EncoderParams params_;
  RandomStream rng_;
  Wheel left_, right_;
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
