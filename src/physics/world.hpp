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

/// True where Box2D's profiling clock is stopped in this program (box2d_timer.cpp): its
/// b2Profile then reads 0, and no step pays for the clock.
bool box2dClockStopped();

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
  /// Box2D's solver iterations a step (b2World::Step's arguments), and whether robots get
  /// continuous collision (time of impact against everything, as bullets). Box2D's own
  /// recommendations, 8, 3 and true, unless a scenario asks otherwise. Call before adding robots.
  void setSolver(int velocity_iterations, int position_iterations, bool continuous);
  /// When false, robots pass through each other (they still hit static geometry); their
  /// overlaps are still reported as contacts. Call before adding robots.
  void setRobotCollisions(bool enabled);

  /// Sets the robot's motion for the next step from a body-frame twist held over it. A
  /// differential drive with constant wheel speeds moves on an exact arc, so the step aims at
  /// the arc's end: the chord velocity v sinc(w dt/2) along the midpoint heading theta + w dt/2,
  /// and w. Box2D's explicit Euler step (x += v dt, theta += w dt) then lands on the arc, where
  /// holding the heading over the tick would be first order in dt. Contacts still act.
  void drive(int robot, const Twist& body);
  /// Advances the world by dt and collects contact events. Box2D steps only the robots that
  /// can touch something this step (a contact, or another body within reach of their swept
  /// disc); the others move as Box2D would move them, computed here in Box2D's own float
  /// arithmetic, so their state is the same bits and Box2D's fixed cost per step and per
  /// island is paid only near contact. What can differ from stepping every body is the
  /// broadphase's tree, and with it the order in which Box2D creates several new contacts.
  /// A robot's query of the broadphase is skipped where it provably finds nothing: no static
  /// fixture's tree box and no other robot's bound on its tree box overlaps the query's box,
  /// seen in a grid (so the robots handed to Box2D are the same, at a cost that does not grow
  /// with the tree).
  void step();
  /// Steps every body in Box2D every step (the reference the tests compare free flight with).
  void setStepEveryBody(bool every);
  /// With the prefilter off, every free robot queries Box2D's broadphase each step (the
  /// reference the tests compare the prefilter with; see step()).
  void setQueryPrefilter(bool on);

  /// Where the steps went, since the world was made.
  struct Stats {
    std::uint64_t box2d_steps = 0;  ///< steps that called Box2D at all
    std::uint64_t robot_steps_in_box2d = 0;
    std::uint64_t robot_steps_free = 0;
    std::uint64_t broadphase_queries = 0;  ///< queries made for robots that might fly free
    std::uint64_t queries_skipped = 0;     ///< ... and skipped: they could have found nothing
  };
  const Stats& stats() const { return stats_; }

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
  Stats stats_;
};

}  // namespace formsim
