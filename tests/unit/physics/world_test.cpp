// The Box2D adapter's contacts: a contact's beginning is reported once, in the step it begins,
// for each robot involved; touching() counts the contacts a robot is in now; with robot-robot
// collisions off the robots pass through each other and their overlap is still counted.
#include "physics/world.hpp"

#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>
#include <vector>

namespace formsim {
namespace {

constexpr double kDt = 0.01;
constexpr double kLength = 0.58, kWidth = 0.52, kMass = 20.0;  // the Volksbot's footprint

struct Begun {
  double time;  // s, the end of the step that reported it
  int robot, other;
};
// Box2D keeps a skin of b2_polygonRadius = 1 cm around each polygon, so a contact begins up to
// 2 cm (at 0.5 m/s: 0.04 s) before the footprints themselves touch.
constexpr double kSkinTime = 0.04;

// Drives robot 0 at `v` (m/s) for `steps` steps, robot 1 (if any) standing; collects every
// contact-begin event with the time it appeared.
std::vector<Begun> drive(PhysicsWorld& w, double v, int steps, int first_step = 0) {
  std::vector<Begun> events;
  for (int i = 0; i < steps; ++i) {
    w.drive(0, {v, 0.0});
    if (w.robotCount() > 1) w.drive(1, {});
    w.step();
    for (const ContactEvent& e : w.contactsBegun())
      events.push_back({(first_step + i + 1) * kDt, e.robot, e.other});
  }
  return events;
}

// b2Contact keeps "its table of contact kinds is filled" as a protected static; a subclass
// may read it.
struct ContactTables : b2Contact {
  static bool ready() { return s_initialized; }
};

// ctest runs each test in a process of its own, where no contact was made before this one.
// Box2D would fill the table at its first contact, unguarded, on whichever sweep thread met it
// first; formsim fills it when the first world is made, once for all threads.
TEST(PhysicsWorld, ItsFirstWorldFillsBox2dsContactTablesBeforeAnyContact) {
  const PhysicsWorld w(kDt);
  EXPECT_TRUE(ContactTables::ready());
}

TEST(PhysicsWorld, ARobotRobotContactBeginsOnceForEachRobot) {
  PhysicsWorld w(kDt);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  w.addRobot({1.0, 0.0, std::numbers::pi}, kLength, kWidth, kMass);
  // The gap is 1 - 0.58 = 0.42 m; at 0.5 m/s it closes after 0.84 s. Then robot 0 keeps
  // pushing for 2 s: still one contact, begun once.
  const std::vector<Begun> events = drive(w, 0.5, 300);
  ASSERT_EQ(events.size(), 2u);
  EXPECT_EQ(events[0].time, events[1].time);
  EXPECT_LE(events[0].time, 0.84);
  EXPECT_GE(events[0].time, 0.84 - kSkinTime);
  EXPECT_TRUE((events[0].robot == 0 && events[0].other == 1 && events[1].robot == 1 &&
               events[1].other == 0) ||
              (events[0].robot == 1 && events[0].other == 0 && events[1].robot == 0 &&
               events[1].other == 1));
  EXPECT_EQ(w.touching(0), 1);
  EXPECT_EQ(w.touching(1), 1);
  EXPECT_GT(w.pose(1).x, 1.5);  // pushed: collisions are on by default

  // Backing away ends the contact; driving in again begins a second one.
  EXPECT_TRUE(drive(w, -0.5, 100).empty());
  EXPECT_EQ(w.touching(0), 0);
  EXPECT_EQ(w.touching(1), 0);
  EXPECT_EQ(drive(w, 0.5, 200).size(), 2u);
  EXPECT_EQ(w.touching(0), 1);
}

TEST(PhysicsWorld, AWallContactNamesNoOtherRobot) {
  PhysicsWorld w(kDt);
  w.addWall({{2.0, -5.0}, {2.0, 5.0}}, false);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  // The front reaches x = 2 after (2 - 0.29) / 0.5 = 3.42 s.
  const std::vector<Begun> events = drive(w, 0.5, 500);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].robot, 0);
  EXPECT_EQ(events[0].other, -1);
  EXPECT_LE(events[0].time, 3.42);
  EXPECT_GE(events[0].time, 3.42 - kSkinTime);
  EXPECT_EQ(w.touching(0), 1);
  EXPECT_LT(w.pose(0).x, 2.0 - 0.29 + 0.02);  // the wall holds it
}

TEST(PhysicsWorld, WithRobotCollisionsOffOverlapsAreStillCounted) {
  PhysicsWorld w(kDt);
  w.setRobotCollisions(false);
  w.addWall({{4.0, -5.0}, {4.0, 5.0}}, false);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  w.addRobot({1.0, 0.0, std::numbers::pi}, kLength, kWidth, kMass);
  // Robot 0 drives through robot 1: the overlap lasts from x0 = 0.42 to x0 = 1.58.
  std::vector<Begun> events = drive(w, 0.5, 150);  // x0 = 0.75: inside robot 1
  ASSERT_EQ(events.size(), 2u);
  EXPECT_LE(events[0].time, 0.84);
  EXPECT_GE(events[0].time, 0.84 - kSkinTime);
  EXPECT_EQ(w.touching(0), 1);
  EXPECT_EQ(w.touching(1), 1);
  EXPECT_TRUE(drive(w, 0.5, 250, 150).empty());  // x0 = 2.0: through and out again
  EXPECT_EQ(w.touching(0), 0);
  EXPECT_EQ(w.touching(1), 0);
  EXPECT_NEAR(w.pose(0).x, 2.0, 0.02);  // neither robot was pushed
  EXPECT_NEAR(w.pose(1).x, 1.0, 1e-6);
  // Static geometry still stops them.
  events = drive(w, 0.5, 600, 400);
  ASSERT_EQ(events.size(), 1u);
  EXPECT_EQ(events[0].other, -1);
  EXPECT_LT(w.pose(0).x, 4.0 - 0.29 + 0.02);
}

// ARGoS's dynamics2d setting (one iteration) without time of impact: contacts are cheaper and
// softer, and still hold a robot driven at 0.5 m/s against a wall and against another robot
// (at 0.5 m/s a step moves 5 mm, far less than a body, so nothing tunnels).
TEST(PhysicsWorld, OneIterationWithoutTimeOfImpactStillHoldsRobotsApart) {
  PhysicsWorld w(kDt);
  w.setSolver(1, 1, false);
  w.addWall({{4.0, -5.0}, {4.0, 5.0}}, false);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  w.addRobot({2.0, 0.0, 0.0}, kLength, kWidth, kMass);
  double gap_min = 1.0;
  for (int i = 0; i < 1000; ++i) {  // 10 s: robot 0 pushes robot 1, then both meet the wall
    w.drive(0, {0.5, 0.0});
    w.step();
    gap_min = std::min(gap_min, w.pose(1).x - w.pose(0).x - kLength);
  }
  EXPECT_GT(gap_min, -0.03);                           // overlaps of at most Box2D's skins
  EXPECT_LT(w.pose(1).x, 4.0 - 0.5 * kLength + 0.03);  // the wall holds the pushed robot
  EXPECT_GT(w.pose(1).x, 2.0 + 0.5);                   // which was pushed
  EXPECT_GT(w.touching(0), 0);
}

TEST(PhysicsWorld, TheSolverIsSetBeforeRobotsAndTakesAnIterationOfEach) {
  PhysicsWorld w(kDt);
  EXPECT_THROW(w.setSolver(0, 3, true), std::invalid_argument);
  EXPECT_THROW(w.setSolver(8, 0, true), std::invalid_argument);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  EXPECT_THROW(w.setSolver(1, 1, false), std::logic_error);
}

TEST(PhysicsWorld, CollisionsCanOnlyBeSwitchedBeforeRobotsExist) {
  PhysicsWorld w(kDt);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  EXPECT_THROW(w.setRobotCollisions(false), std::logic_error);
}

}  // namespace
}  // namespace formsim

namespace formsim {
namespace {

// The exact end of a constant twist held for time t from p: an arc (a line when omega = 0).
Pose2 arcEnd(const Pose2& p, const Twist& tw, double t) {
  if (tw.omega == 0.0)
    return {p.x + tw.v * t * std::cos(p.theta), p.y + tw.v * t * std::sin(p.theta), p.theta};
  const double r = tw.v / tw.omega, th = p.theta + tw.omega * t;
  return {p.x + r * (std::sin(th) - std::sin(p.theta)),
          p.y - r * (std::cos(th) - std::cos(p.theta)), wrapAngle(th)};
}

TEST(PhysicsWorld, AConstantTwistTracesTheExactArcAtEveryRate) {
  // 0.8 m/s for 20 s of 4.5 turns (radius 0.57 m), away from any wall, ending a diameter
  // d = 1.13 m from the start. Holding the heading over the step (explicit Euler) turns every
  // step by -w dt/2, so it ends d w dt/2 = 0.8 m/s * dt off: 32 mm at 25 Hz, 1 mm at 800 Hz.
  // The arc per step lands on the circle up to float rounding.
  const Twist tw{0.8, 9.0 * std::numbers::pi / 20.0};
  for (const double rate : {25.0, 50.0, 100.0, 200.0, 400.0, 800.0}) {
    PhysicsWorld w(1.0 / rate);
    const Pose2 start{3.0, -2.0, 0.3};
    w.addRobot(start, kLength, kWidth, kMass);
    const int steps = static_cast<int>(20.0 * rate);
    for (int i = 0; i < steps; ++i) {
      w.drive(0, tw);
      w.step();
    }
    const Pose2 want = arcEnd(start, tw, steps / rate);
    const Pose2 got = w.pose(0);
    EXPECT_LT((got.position() - want.position()).norm(), 1e-6) << rate << " Hz";
    EXPECT_LT(std::abs(wrapAngle(got.theta - want.theta)), 1e-6) << rate << " Hz";
  }
}

TEST(PhysicsWorld, AContactStillStopsTheArc) {
  // The arc aims the velocity; Box2D's solver still has the last word in a collision.
  PhysicsWorld w(kDt);
  w.addBox({2.0, 0.0}, {0.2, 4.0}, 0.0);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  for (int i = 0; i < 500; ++i) {
    w.drive(0, {0.5, 0.0});
    w.step();
  }
  EXPECT_LT(w.pose(0).x, 2.0 - 0.1 - 0.5 * kLength + 0.03);
  EXPECT_GT(w.touching(0), 0);
}

}  // namespace
}  // namespace formsim
