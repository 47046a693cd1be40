// Free flight: Box2D steps only the robots that can touch something, the others are moved as
// Box2D would move them. A world stepped that way must give the same bits as one in which
// Box2D steps every body, tick by tick: poses, contact events and contact counts, in crowds
// that bump into walls, boxes and each other, with robot collisions on and off, and after a
// kidnapping.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdint>
#include <cstring>
#include <numbers>
#include <random>
#include <vector>

#include "physics/world.hpp"

namespace formsim {
namespace {

constexpr double kLength = 0.58, kWidth = 0.52, kMass = 20.0;  // the Volksbot's footprint

struct Crowd {
  int robots = 30;
  bool collisions = true;
  double dt = 0.01;
  int ticks = 3000;
  double arena = 12.0;  // m, side of the walled square
  int kidnap_at = -1;   // tick at which robot 0 is moved to the arena's centre
  // Compare only until a robot is in two contacts at once: there Box2D's result depends on the
  // order in which it created the contacts, which follows its broadphase tree's history, and
  // free flight builds that tree differently (see PhysicsWorld::step).
  bool until_multi_contact = false;
};

struct Outcome {
  PhysicsWorld::Stats stats;
  int ticks_compared = 0;
  std::uint64_t contacts = 0;
};

bool sameBits(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }

void build(PhysicsWorld& w, const Crowd& c) {
  const double h = 0.5 * c.arena;
  w.addWall({{-h, -h}, {h, -h}, {h, h}, {-h, h}}, true);
  w.addBox({1.0, 1.5}, {1.0, 0.4}, 0.3);
  w.addBox({-2.0, -1.0}, {0.5, 2.0}, 0.0);
  w.setRobotCollisions(c.collisions);
  // A grid of starts 1.4 m apart, headings spread: no two overlap.
  const int side = static_cast<int>(std::ceil(std::sqrt(c.robots)));
  for (int k = 0; k < c.robots; ++k) {
    const double x = -h + 1.0 + 1.4 * (k % side), y = -h + 1.0 + 1.4 * (k / side);
    w.addRobot({x, y, 0.7 * k}, kLength, kWidth, kMass);
  }
}

// The crowd's motion, the same for two worlds: random twists held for 40 ticks (one seeded
// stream for both) and the kidnapping.
class CrowdDriver {
 public:
  CrowdDriver(const Crowd& c, std::uint64_t seed)
      : c_(c), rng_(seed), twist_(static_cast<std::size_t>(c.robots)) {}
  // Before step t of both worlds.
  void drive(int t, PhysicsWorld& a, PhysicsWorld& b) {
    if (t % 40 == 0)
      for (Twist& tw : twist_) tw = {speed_(rng_), turn_(rng_)};
    if (t == c_.kidnap_at) {
      a.setPose(0, {0.0, 0.0, 1.0});
      b.setPose(0, {0.0, 0.0, 1.0});
    }
    for (int i = 0; i < c_.robots; ++i) {
      a.drive(i, twist_[static_cast<std::size_t>(i)]);
      b.drive(i, twist_[static_cast<std::size_t>(i)]);
    }
  }

 private:
  const Crowd& c_;
  std::mt19937_64 rng_;
  std::uniform_real_distribution<double> speed_{-0.3, 1.2}, turn_{-1.5, 1.5};
  std::vector<Twist> twist_;
};

// Runs the crowd (CrowdDriver) and compares the two worlds at every tick.
Outcome compare(const Crowd& c) {
  PhysicsWorld every(c.dt), free(c.dt);
  every.setStepEveryBody(true);
  build(every, c);
  build(free, c);
  CrowdDriver driver(c, 7);
  Outcome out;
  for (int t = 0; t < c.ticks; ++t) {
    bool multi = false;
    for (int i = 0; i < c.robots; ++i) multi = multi || every.touching(i) >= 2;
    if (c.until_multi_contact && multi) break;
    driver.drive(t, every, free);
    every.step();
    free.step();
    for (int i = 0; i < c.robots; ++i) {
      const Pose2 a = every.pose(i), b = free.pose(i);
      EXPECT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.theta, b.theta))
          << "robot " << i << " at tick " << t << " dx " << a.x - b.x << " dy " << a.y - b.y
          << " dth " << a.theta - b.theta << " touching " << every.touching(i);
      EXPECT_EQ(every.touching(i), free.touching(i)) << "robot " << i << " at tick " << t;
    }
    const auto& ea = every.contactsBegun();
    const auto& eb = free.contactsBegun();
    EXPECT_EQ(ea.size(), eb.size()) << "tick " << t;
    // The same set of contacts; Box2D may report new ones in another order.
    for (const ContactEvent& e : ea) {
      bool found = false;
      for (const ContactEvent& f : eb) found = found || (e.robot == f.robot && e.other == f.other);
      EXPECT_TRUE(found) << "tick " << t;
    }
    out.contacts += ea.size();
    out.ticks_compared = t + 1;
    if (::testing::Test::HasFailure()) break;
  }
  EXPECT_GT(out.contacts, 20u) << "the crowd must actually collide for this test to mean anything";
  out.stats = free.stats();
  return out;
}

TEST(FreeFlight, SameBitsAsSteppingEveryBodyInACollidingCrowd) {
  Crowd c;
  c.kidnap_at = 2000;
  const Outcome o = compare(c);
  EXPECT_EQ(o.ticks_compared, c.ticks);
  // Both paths are exercised: a sixth of the robot-steps are free in this crowd, which
  // piles up against the walls.
  EXPECT_GT(o.stats.robot_steps_free, o.stats.robot_steps_in_box2d / 10);
  EXPECT_GT(o.stats.robot_steps_in_box2d, 0u);
}

TEST(FreeFlight, SameBitsWithRobotCollisionsOff) {
  Crowd c;
  c.collisions = false;
  const Outcome o = compare(c);
  EXPECT_EQ(o.ticks_compared, c.ticks);
  EXPECT_GT(o.stats.robot_steps_free, 0u);
}

TEST(FreeFlight, SameBitsInADenseCrowdUntilARobotIsInTwoContacts) {
  Crowd c;
  c.robots = 49;
  c.arena = 11.0;
  c.dt = 1.0 / 50.0;
  c.until_multi_contact = true;
  const Outcome o = compare(c);
  EXPECT_GT(o.ticks_compared, 50);  // 68: the first pile forms after 1.4 s
}

// The query prefilter skips a robot's broadphase query only where it would have found nothing:
// with it and without it the same robots go to Box2D at every step, so the worlds are the same
// bits, and most queries of a spread-out crowd are skipped.
void comparePrefilter(const Crowd& c, double min_skipped_share) {
  PhysicsWorld with(c.dt), without(c.dt);
  without.setQueryPrefilter(false);
  build(with, c);
  build(without, c);
  CrowdDriver driver(c, 11);
  for (int t = 0; t < c.ticks; ++t) {
    driver.drive(t, with, without);
    with.step();
    without.step();
    ASSERT_EQ(with.stats().robot_steps_in_box2d, without.stats().robot_steps_in_box2d)
        << "tick " << t;
    ASSERT_EQ(with.stats().box2d_steps, without.stats().box2d_steps) << "tick " << t;
    for (int i = 0; i < c.robots; ++i) {
      const Pose2 a = with.pose(i), b = without.pose(i);
      ASSERT_TRUE(sameBits(a.x, b.x) && sameBits(a.y, b.y) && sameBits(a.theta, b.theta))
          << "robot " << i << " at tick " << t;
      ASSERT_EQ(with.touching(i), without.touching(i)) << "robot " << i << " at tick " << t;
    }
  }
  const PhysicsWorld::Stats& s = with.stats();
  EXPECT_EQ(without.stats().queries_skipped, 0u);
  EXPECT_EQ(s.broadphase_queries + s.queries_skipped, without.stats().broadphase_queries);
  EXPECT_GE(static_cast<double>(s.queries_skipped),
            min_skipped_share * static_cast<double>(without.stats().broadphase_queries));
}

TEST(FreeFlight, ThePrefilterSkipsOnlyQueriesThatFindNothing) {
  Crowd crowd;  // colliding, a kidnapping
  crowd.kidnap_at = 2000;
  comparePrefilter(crowd, 0.05);
  Crowd ghosts;
  ghosts.collisions = false;
  comparePrefilter(ghosts, 0.05);
  Crowd sparse;  // 30 robots in a 40 m square: most of them alone most of the time
  sparse.arena = 40.0;
  comparePrefilter(sparse, 0.3);
}

// The prefilter keeps what it learnt of a robot's surroundings for as long as nothing can
// have closed the gap. Where the gap closes - two robots meeting head-on at full speed, a robot
// moved by hand next to another or to a wall - it must look again, in time: the worlds with
// and without it hand the same robots to Box2D at every step, and every query the prefilter
// does not skip is one the reference makes.
TEST(FreeFlight, ThePrefilterLooksAgainWhenRobotsComeClose) {
  // Without walls only the robots' gaps bound the prefilter's memory; with them the walls'.
  for (const bool walls : {false, true}) {
    const auto run = [walls](bool prefilter) {
      PhysicsWorld w(0.01);
      w.setQueryPrefilter(prefilter);
      if (walls) w.addWall({{-20.0, -20.0}, {20.0, -20.0}, {20.0, 20.0}, {-20.0, 20.0}}, true);
      w.addRobot({-8.0, 0.0, 0.0}, kLength, kWidth, kMass);
      w.addRobot({8.0, 0.0, std::numbers::pi}, kLength, kWidth, kMass);
      w.addRobot({0.0, 10.0, 0.0}, kLength, kWidth, kMass);
      w.addRobot({0.0, -10.0, 0.0}, kLength, kWidth, kMass);
      std::vector<std::uint64_t> in_box2d;
      for (int t = 0; t < 1200; ++t) {
        if (t == 900) w.setPose(2, {0.0, -9.3, 0.0});   // beside robot 3
        if (t == 1000) w.setPose(3, {19.4, 0.0, 0.0});  // beside the east wall
        w.drive(0, {t < 800 ? 2.0 : 0.0, 0.0});         // 0 and 1 meet head-on
        w.drive(1, {t < 800 ? 2.0 : 0.0, 0.0});
        w.drive(2, {0.1, 0.0});
        w.drive(3, {0.1, 0.0});
        w.step();
        in_box2d.push_back(w.stats().robot_steps_in_box2d);
      }
      return std::pair{in_box2d, w.stats()};
    };
    const auto [with, with_stats] = run(true);
    const auto [without, without_stats] = run(false);
    for (std::size_t t = 0; t < with.size(); ++t)
      ASSERT_EQ(with[t], without[t]) << "walls " << walls << " tick " << t;
    EXPECT_GT(with_stats.robot_steps_in_box2d, 0u);  // the meetings did reach Box2D
    EXPECT_GT(with_stats.queries_skipped, with_stats.broadphase_queries);
  }
}

// Geometry added while the world runs is seen by the prefilter's next check of every robot.
TEST(FreeFlight, ThePrefilterSeesGeometryAddedLater) {
  const auto run = [](bool prefilter) {
    PhysicsWorld w(0.01);
    w.setQueryPrefilter(prefilter);
    w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
    w.addRobot({0.0, 5.0, 0.0}, kLength, kWidth, kMass);
    std::vector<std::uint64_t> in_box2d;
    for (int t = 0; t < 400; ++t) {
      // Across robot 0's way, 2 cm ahead of its front (it is at x = 0.5 m): it touches within
      // the prefilter's memory of a world without walls.
      if (t == 100) w.addBox({0.5 + 0.5 * kLength + 0.02 + 0.1, 0.0}, {0.2, 2.0}, 0.0);
      w.drive(0, {0.5, 0.0});
      w.drive(1, {0.5, 0.0});
      w.step();
      in_box2d.push_back(w.stats().robot_steps_in_box2d);
    }
    return std::pair{in_box2d, w.pose(0)};
  };
  const auto [with, with_pose] = run(true);
  const auto [without, without_pose] = run(false);
  for (std::size_t t = 0; t < with.size(); ++t) ASSERT_EQ(with[t], without[t]) << "tick " << t;
  EXPECT_GT(with.back(), 0u);
  EXPECT_LT(with_pose.x, 0.6);  // stopped by the box
  EXPECT_EQ(with_pose.x, without_pose.x);
}

TEST(FreeFlight, ALoneRobotNeverCallsBox2d) {
  PhysicsWorld w(0.01);
  w.addRobot({0.0, 0.0, 0.0}, kLength, kWidth, kMass);
  for (int t = 0; t < 1000; ++t) {
    w.drive(0, {0.8, 0.5});
    w.step();
  }
  EXPECT_EQ(w.stats().box2d_steps, 0u);
  EXPECT_EQ(w.stats().robot_steps_free, 1000u);
}

}  // namespace
}  // namespace formsim
