// The Volksbot: a differential-drive robot. Nominal values are what the robot's software
// believes (and what odometry uses); true values are what the simulated hardware does. Their
// difference is the systematic odometry error of UMBmark (Borenstein & Feng 1996):
//   E_d = D_R / D_L   (ratio of the true wheel diameters, right over left)
//   E_b = b_true / b_nominal
#pragma once

#include "core/pose.hpp"
#include "core/schema.hpp"

namespace formsim {

struct VolksbotParams {
  // JMUWRobotics/volksbot, ros2_ws/src/volksbot/config/rovers.yaml: VMC rovers have 25 cm
  // wheel diameter and 44 cm wheel base (EPOS rovers 26 cm and 50 cm).
  double wheel_radius = 0.125;     ///< nominal wheel radius, m
  double wheel_separation = 0.44;  ///< nominal wheel base b, m
  // The group's ROS 1 navigation config caps forward speed at 0.8 m/s; as a wheel limit that is
  // 0.8 / 0.125 = 6.4 rad/s.
  double max_wheel_speed = 6.4;  ///< rad/s, each wheel
  // Not published for the Volksbot; 8 rad/s^2 (1 m/s^2 at the rim) is a typical indoor value
  // and lets the robot reach 0.3 m/s in 0.3 s.
  double max_wheel_accel = 8.0;  ///< rad/s^2, each wheel
  // Volksbot RT3 chassis footprint (Fraunhofer IAIS product sheet), about 0.58 m x 0.52 m;
  // formation experiments with a 0.5 m safety margin need the real size, not a point.
  double length = 0.58;  ///< collision box along the heading, m
  double width = 0.52;   ///< collision box across, m
  double mass = 20.0;    ///< kg (RT3 sheet: about 20 kg without payload)
  double e_d = 1.0;      ///< UMBmark E_d (true D_R / D_L), 1 = none
  double e_b = 1.0;      ///< UMBmark E_b (true b / nominal b), 1 = none

  /// True radii per Borenstein: D_L = 2/(E_d+1) D, D_R = 2/(1/E_d+1) D (mean diameter kept).
  double trueLeftRadius() const { return wheel_radius * 2.0 / (e_d + 1.0); }
  double trueRightRadius() const { return wheel_radius * 2.0 / (1.0 / e_d + 1.0); }
  double trueSeparation() const { return wheel_separation * e_b; }
  /// The forward speed the wheel limit allows, m/s (0.8 for the defaults).
  double maxSpeed() const { return max_wheel_speed * wheel_radius; }
  /// The turn rate on the spot the wheel limit allows, rad/s.
  double maxAngularSpeed() const { return 2.0 * maxSpeed() / wheel_separation; }

  static const Schema<VolksbotParams>& schema() {
    using V = VolksbotParams;
    static const Schema<V> s =
        Schema<V>()
            .number("wheel_radius", &V::wheel_radius, "m", Range::closed(0.01, 1.0),
                    "nominal wheel radius")
            .number("wheel_separation", &V::wheel_separation, "m", Range::closed(0.05, 5.0),
                    "nominal wheel base b")
            .number("max_wheel_speed", &V::max_wheel_speed, "rad/s", Range::closed(0.01, 100.0),
                    "each wheel's speed limit (6.4 rad/s = 0.8 m/s forward)")
            .number("max_wheel_accel", &V::max_wheel_accel, "rad/s^2", Range::closed(0.01, 1000.0),
                    "each wheel's acceleration limit")
            .number("length", &V::length, "m", Range::closed(0.01, 10.0),
                    "collision box along the heading")
            .number("width", &V::width, "m", Range::closed(0.01, 10.0), "collision box across")
            .number("mass", &V::mass, "kg", Range::closed(0.1, 1000.0), "body mass")
            .number("e_d", &V::e_d, "", Range::closed(0.5, 2.0),
                    "UMBmark E_d: true D_R / D_L, 1 = none")
            .number("e_b", &V::e_b, "", Range::closed(0.5, 2.0),
                    "UMBmark E_b: true b / nominal b, 1 = none");
    return s;
  }
};

/// Wheel angular speeds, rad/s.
struct WheelSpeeds {
  double left = 0.0;
  double right = 0.0;
};

/// Turns a body command into wheel speeds the way the robot's firmware does (nominal geometry),
/// scales both wheels down together when one exceeds the speed limit (keeping the curvature),
/// and then limits each wheel's acceleration over dt.
WheelSpeeds wheelTargets(const Twist& cmd, const VolksbotParams& p);
WheelSpeeds limitAcceleration(const WheelSpeeds& target, const WheelSpeeds& current, double dt,
                              const VolksbotParams& p);
/// The body twist the true wheels produce (true radii and separation).
Twist trueBodyTwist(const WheelSpeeds& w, const VolksbotParams& p);

}  // namespace formsim
