// The one adapter to Box2D 2.4. Only src/physics/ includes <box2d/...>: a move to Box2D v3
// touches this folder alone. Units are SI (metres, kilograms, seconds), which suit Box2D's
// tuning for objects of 0.1-10 m.
#pragma once

#include <cstdint>
#include <memory>
#include <vector>

#include "core/pose.hpp"

namespace formsim {

/// A contact that began during the last step between a robot and a wall or another robot.
struct ContactEvent {
  int robot = -1;  ///< robot index
  int other = -1;  ///< the other robot's index, or -1 for static geometry
};

class PhysicsWorld {
 public:
  /// `dt` is the fixed physics step, s.
  explicit PhysicsWorld(double dt);
  ~PhysicsWorld();
  PhysicsWorld(const PhysicsWorld&) = delete;
  PhysicsWorld& operator=(const PhysicsWorld&) = delete;

  // Static geometry.
  void addBox(const Vec2& center, const Vec2& size, double angle);
  /// A wall along a polyline; `closed` joins the last point to the first.
  void addWall(const std::vector<Vec2>& points, bool closed);
  /// Many axis-aligned boxes in one static body (merged occupancy-grid cells).
  void addBoxes(const std::vector<std::pair<Vec2, Vec2>>& center_and_size);

  /// A robot with a box footprint (length along its heading). Returns its index.
  int addRobot(const Pose2& start, double length, double width, double mass);
  /// When false, robots pass through each other (they still hit static geometry); their
  /// overlaps are still reported as contacts. Call before adding robots.
  void setRobotCollisions(bool enabled);

  /// Sets the robot's motion for the next step from a body-frame twist held over it. A
  /// differential drive with constant wheel speeds moves on an exact arc, so the step aims at
  /// the arc's end: the chord velocity v sinc(w dt/2) along the midpoint heading theta + w dt/2,
  /// and w. Box2D's explicit Euler step (x += v dt, theta += w dt) then lands on the arc, where
  /// holding the heading over the tick would be first order in dt. Contacts still act.
  void drive(int robot, const Twist& body);
  /// Advances the world by dt and collects contact events.
  void step();

  /// The true pose, in double precision: Box2D's float state plus where the arc put it (see
  /// step()), so the truth does not gather float rounding over thousands of ticks.
  Pose2 pose(int robot) const;
  /// Moves a robot instantly (a kidnapping); its velocity is kept.
  void setPose(int robot, const Pose2& pose);
  /// Contacts that began in the last step.
  const std::vector<ContactEvent>& contactsBegun() const { return begun_; }
  /// Number of contacts the robot is in now.
  int touching(int robot) const;
  int robotCount() const;

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
  std::vector<ContactEvent> begun_;
};

}  // namespace formsim
