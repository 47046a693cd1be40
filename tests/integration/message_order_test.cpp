// Issue 10, message order: with link jitter the leader's points (the first two go out in one
// tick) can arrive out of order. Checked by simulation on the shipped scenarios: each follower
// builds its track in leader order whatever the arrival order, and the offset follower no longer
// starts on the wrong side of its leader (min_separation 0.19 m, 3.5 m mean formation error).
#include <gtest/gtest.h>

#include <algorithm>
#include <memory>
#include <vector>

#include "control/distance_follower.hpp"
#include "control/offset_follower.hpp"
#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;

// Wraps the scenario's follower so the test can look at its track after the run, and remembers
// how it was configured so a twin can be built.
class Watched : public Controller {
 public:
  Watched(std::unique_ptr<Controller> inner, FollowerBase** seen)
      : inner_(std::move(inner)), seen_(seen) {
    *seen_ = dynamic_cast<FollowerBase*>(inner_.get());
  }
  void configure(const ParamSet& params, const ControllerContext& context) override {
    inner_->configure(params, context);
  }
  void reset(const Pose2& start) override { inner_->reset(start); }
  void compute(const Observation& obs, ControlOutput& out) override { inner_->compute(obs, out); }
  bool finished() const override { return inner_->finished(); }
  std::optional<FormationGoal> formationGoal() const override { return inner_->formationGoal(); }

 private:
  std::unique_ptr<Controller> inner_;
  FollowerBase** seen_;
};

ControllerRegistry watching(const std::string& type, FollowerBase** seen) {
  ControllerRegistry r;
  const ControllerRegistry builtins = builtinControllers();
  for (ControllerInfo info : builtins.entries()) {
    if (info.type == type) {
      auto create = info.create;
      info.create = [create, seen] { return std::make_unique<Watched>(create(), seen); };
    }
    r.add(std::move(info));
  }
  return r;
}

// The track a twin of the follower builds from the same received points delivered at once in
// leader order, standing at its start (nothing passed).
std::vector<Vec2> inOrderTrack(const ScenarioSpec& spec, const RobotSpec& robot,
                               const FollowerBase& live) {
  const ControllerRegistry registry = builtinControllers();
  std::unique_ptr<Controller> twin = registry.find(robot.controller_type)->create();
  ControllerContext context;
  context.robot = robot.name;
  context.leader = robot.leader;
  context.period = spec.dt * robot.control_every;
  context.limits = {10.0, 100.0};
  twin->configure(robot.controller_params, context);
  const Pose2 start = robot.start;
  twin->reset(start);
  std::vector<Message> inbox;
  for (const auto& [index, rp] : live.received())
    inbox.push_back({kTopicPath, robot.leader, 0, 0, {rp.p.x(), rp.p.y(), double(index)}});
  ControlOutput out;
  twin->compute({0, 0.0, start, inbox}, out);
  return dynamic_cast<const FollowerBase&>(*twin).track().points();
}

struct Condition {
  std::uint64_t jitter;
  double loss;
};

struct Tally {
  int broken = 0;  // offset follower only: the wrong-side start
  int stale = 0;   // late points dropped because their place was behind the follower
};

// 30 seeds of `scenario` under `c`, each checked for a track in leader order.
Tally runSeeds(const std::string& scenario, const std::string& type, const Condition& c,
               double duration) {
  Tally t;
  ScenarioSpec spec = loadShipped(scenario);
  spec.max_ticks = static_cast<std::uint64_t>(std::llround(duration / spec.dt));
  spec.record_every = 50;
  spec.network.jitter = c.jitter;
  spec.network.loss = c.loss;
  const auto follower = std::find_if(spec.robots.begin(), spec.robots.end(),
                                     [&](const RobotSpec& r) { return r.controller_type == type; });
  for (std::uint64_t seed = 1; seed <= 30; ++seed) {
    spec.seed = seed;
    FollowerBase* live = nullptr;
    Simulation sim(spec, watching(type, &live));
    sim.run();
    const RunResult r = sim.result();
    EXPECT_EQ(live->track().points(), inOrderTrack(spec, *follower, *live))
        << scenario << " jitter " << c.jitter << " loss " << c.loss << " seed " << seed;
    t.stale += static_cast<int>(live->stalePoints());
    if (type != "offset_follower") continue;
    // The wrong-side start: the follower crosses its leader (0.19 m) and falls 4-6 m behind
    // (mean formation error 3.76 m over these 30 s; working runs 0.5-1.5 m, the slow ones
    // under 5 % loss, and never nearer than 1.1 m).
    const double min_sep = metric(r, follower->name, "min_separation");
    const double fe = metric(r, follower->name, "formation_error_mean");
    t.broken += min_sep < 0.25 || fe > 2.5;
  }
  return t;
}

const std::vector<Condition> kConditions = {{0, 0.0},  {1, 0.01}, {2, 0.0}, {2, 0.02},
                                            {3, 0.03}, {4, 0.04}, {5, 0.05}};

TEST(MessageOrder, OffsetFollowerBuildsInLeaderOrderAndNeverStartsOnTheWrongSide) {
  // 30 s cover the start-up, where the swapped first two points did the damage.
  for (const Condition& c : kConditions) {
    const Tally t = runSeeds("eight_offset", "offset_follower", c, 30.0);
    EXPECT_EQ(t.broken, 0) << "jitter " << c.jitter << " loss " << c.loss;
    RecordProperty("broken_j" + std::to_string(c.jitter) + "_l" +
                       std::to_string(static_cast<int>(c.loss * 100)),
                   t.broken);
  }
}

TEST(MessageOrder, DistanceFollowerBuildsInLeaderOrder) {
  for (const Condition& c : kConditions) {
    const Tally t = runSeeds("eight_distance", "distance_follower", c, 30.0);
    RecordProperty("stale_j" + std::to_string(c.jitter) + "_l" +
                       std::to_string(static_cast<int>(c.loss * 100)),
                   t.stale);
  }
}

}  // namespace
}  // namespace formsim
