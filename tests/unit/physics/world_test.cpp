// The Box2D adapter's contacts: a contact's beginning is reported once, in the step it begins,
// for each robot involved; touching() counts the contacts a robot is in now; with robot-robot
// collisions off the robots pass through each other and their overlap is still counted.
#include "physics/world.hpp"

#include <gtest/gtest.h>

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

TEST(PhysicsWorld, CollisionsCanOnlyBeSwitchedBeforeRobotsExist) {
  PhysicsWorld w(kDt);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  EXPECT_THROW(w.setRobotCollisions(false), std::logic_error);
}

}  // namespace
}  // namespace formsim
