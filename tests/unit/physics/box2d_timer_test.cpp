// Box2D's own calls to its profiling clock bind to box2d_timer.cpp's stopped one.
#include <box2d/box2d.h>
#include <gtest/gtest.h>

#include <chrono>

#include "physics/world.hpp"

namespace {

// Spends 20 ms inside Box2D's step, where the step's clock runs.
class SlowListener : public b2ContactListener {
 public:
  int begun = 0;
  void BeginContact(b2Contact*) override {
    ++begun;
    const auto until = std::chrono::steady_clock::now() + std::chrono::milliseconds(20);
    while (std::chrono::steady_clock::now() < until) {
    }
  }
};

TEST(Box2dTimer, StepsReadNoClock) {
  ASSERT_TRUE(formsim::box2dClockStopped());
  { formsim::PhysicsWorld world(0.01); }  // formsim's own first world, as in a run
  b2World world(b2Vec2(0.0f, 0.0f));
  SlowListener listener;
  world.SetContactListener(&listener);
  b2BodyDef def;
  def.type = b2_dynamicBody;
  b2PolygonShape box;
  box.SetAsBox(0.5f, 0.5f);
  world.CreateBody(&def)->CreateFixture(&box, 1.0f);
  def.position.Set(0.5f, 0.0f);  // overlapping the first
  world.CreateBody(&def)->CreateFixture(&box, 1.0f);
  world.Step(0.01f, 8, 3);       // makes the contact and begins it (b2Profile: this step)
  ASSERT_EQ(listener.begun, 1);  // the step did spend the 20 ms
  // Box2D's clock would read >= 20 ms for the step and its collide phase.
  EXPECT_EQ(world.GetProfile().step, 0.0f);
  EXPECT_EQ(world.GetProfile().collide, 0.0f);
  const b2Timer timer;
  EXPECT_EQ(timer.GetMilliseconds(), 0.0f);
}

}  // namespace
