// The localisation claims of the thesis and the issue, checked in the full loop: AMCL bounded
// by the thesis's e_max = 10 cm, odometry drifting, kidnapping recovery, global localisation.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <string>
#include <vector>

#include "scenario_runs.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

double positionError(const Simulation& sim, std::size_t robot) {
  return (sim.estimate(robot).position() - sim.truePose(robot).position()).norm();
}

TEST(AmclSim, BothRobotsStayWithinTenCentimetresOnTheEight) {
  for (const char* scenario : {"eight_distance_amcl", "eight_offset_amcl"}) {
    const RunResult r = runShipped(scenario);
    EXPECT_EQ(r.end_reason, EndReason::finished) << scenario;
    for (const char* robot : {"leader", "follower"}) {
      EXPECT_LE(metric(r, robot, "localization_error_max"), 0.10) << scenario << " " << robot;
      EXPECT_LT(metric(r, robot, "heading_error_rms"), 0.05) << scenario << " " << robot;
    }
  }
}

TEST(AmclSim, OdometryDriftsLapAfterLapWhileAmclStaysBounded) {
  const ScenarioSpec spec = loadShipped("eight_single_amcl", {"robots.solo.path.laps=3"});
  Simulation sim(spec, builtinControllers());
  const double lap_time = 60.0;  // s; a lap of the Eight takes about 64 s at 0.3 m/s
  std::vector<double> odom_err, amcl_err;
  double amcl_max = 0.0;
  while (!sim.done()) {
    sim.step();
    const double t = static_cast<double>(sim.tick()) * spec.dt;
    if (t > 2.0) amcl_max = std::max(amcl_max, positionError(sim, 0));
    if (t >= (static_cast<double>(odom_err.size()) + 1.0) * lap_time && odom_err.size() < 3) {
      odom_err.push_back((sim.odometry(0).position() - sim.truePose(0).position()).norm());
      amcl_err.push_back(positionError(sim, 0));
    }
  }
  ASSERT_EQ(odom_err.size(), 3u);
  EXPECT_GT(odom_err[1], 1.3 * odom_err[0]);
  EXPECT_GT(odom_err[2], 1.2 * odom_err[1]);
  EXPECT_GT(odom_err[2], 0.3);
  EXPECT_LE(amcl_max, 0.10);
  for (double e : amcl_err) EXPECT_LT(e, 0.10);
}

TEST(AmclSim, KidnappedRobotIsFoundAgainWithRecovery) {
  // Teleported 1.5 m at t = 20 s: with augmented MCL (recovery_alpha_slow/fast) the filter
  // injects random particles and is back under 10 cm within 40 s.
  const ScenarioSpec spec = loadShipped(
      "eight_single_amcl", {"robots.solo.amcl.recovery_alpha_slow=0.001",
                            "robots.solo.amcl.recovery_alpha_fast=0.1", "robots.solo.path.laps=3"});
  Simulation sim(spec, builtinControllers());
  const std::uint64_t kidnap = 2000;
  double recovered_at = -1.0;
  int good_ticks = 0;
  while (!sim.done() && sim.tick() < kidnap + 6000) {
    if (sim.tick() == kidnap) {
      const Pose2 p = sim.truePose(0);
      sim.teleport(0, {p.x - 1.5, p.y, p.theta + 0.5});
    }
    sim.step();
    if (sim.tick() > kidnap + 10) {
      good_ticks = positionError(sim, 0) < 0.1 ? good_ticks + 1 : 0;
      // Recovered: 2 s in a row under 10 cm.
      if (good_ticks >= 200 && recovered_at < 0.0)
        recovered_at = static_cast<double>(sim.tick() - kidnap - 200) * spec.dt;
    }
  }
  ASSERT_GE(recovered_at, 0.0) << "not recovered within 60 s";
  EXPECT_LT(recovered_at, 40.0);
  std::printf("kidnapping: recovered %.1f s after the teleport\n", recovered_at);
}

TEST(AmclSim, GlobalLocalisationConvergesInTheLab) {
  const ScenarioSpec spec =
      loadShipped("eight_single_amcl", {"robots.solo.amcl.global_localization=true"});
  Simulation sim(spec, builtinControllers());
  double converged_at = -1.0;
  int good_ticks = 0;
  while (!sim.done() && sim.tick() < 6000) {
    sim.step();
    good_ticks = positionError(sim, 0) < 0.1 ? good_ticks + 1 : 0;
    if (good_ticks >= 200 && converged_at < 0.0)
      converged_at = static_cast<double>(sim.tick() - 200) * spec.dt;
  }
  ASSERT_GE(converged_at, 0.0) << "no convergence within 60 s";
  EXPECT_LT(converged_at, 30.0);
  std::printf("global localisation: converged after %.1f s\n", converged_at);
}

// The amcl_confidence series' columns (series_catalog.cpp).
constexpr std::size_t kWeightCol = 6, kRecoveryCol = 9, kLocalizedCol = 10, kConfidenceCols = 11;

// A good initial pose (the shipped lab runs start the belief at the start pose, 10 cm std):
// the rule holds within the first few filter updates, not at the start (an initial belief is a
// guess), and time_to_localize is the first update it held at, from the recorded series.
TEST(AmclConfidence, AGoodInitialPoseIsLocalizedWithinTheFirstUpdates) {
  const RunResult r = runShipped("eight_single_amcl", {"duration=30"});
  const RobotResult& robot = r.robots.at(0);
  const Series* c = robot.find("amcl_confidence");
  const Series* t = robot.find("amcl_confidence_time");
  ASSERT_NE(c, nullptr);
  ASSERT_NE(t, nullptr);
  ASSERT_EQ(c->cols, kConfidenceCols);
  ASSERT_EQ(c->rows(), t->data.size());
  ASSERT_GT(c->rows(), 20u);
  std::size_t first = c->rows();
  for (std::size_t k = 0; k < c->rows() && first == c->rows(); ++k)
    if (c->data[k * kConfidenceCols + kLocalizedCol] == 1.0) first = k;
  // localized_updates (3) passing updates in a row: the third update at the earliest.
  EXPECT_GE(first, 2u);
  EXPECT_LE(first, 4u);
  EXPECT_DOUBLE_EQ(metric(r, "solo", "time_to_localize"), t->data.at(first));
  EXPECT_GT(metric(r, "solo", "localized_fraction"), 0.9);
  for (std::size_t k = first; k < c->rows(); ++k)
    EXPECT_GE(c->data[k * kConfidenceCols + kWeightCol], 0.9) << "update " << k;
}

struct Localizing {
  bool first_update_localized = true;
  double localized_at = -1.0;  // s; < 0: never
  double error_then = 0.0;     // m, the estimate's error when the rule first held
};

Localizing runUntilLocalized(const ScenarioSpec& spec, std::uint64_t ticks) {
  Simulation sim(spec, builtinControllers());
  Localizing out;
  EXPECT_FALSE(sim.confidence(0)->localized);
  while (!sim.done() && sim.tick() < ticks) {
    sim.step();
    const PoseConfidence& c = *sim.confidence(0);
    if (c.updates == 1) out.first_update_localized = c.localized;
    if (c.localized && out.localized_at < 0.0) {
      out.localized_at = static_cast<double>(sim.tick()) * spec.dt;
      out.error_then = positionError(sim, 0);
    }
  }
  return out;
}

// From a uniform belief over the lab the rule is false at the start and at the first update
// (however peaked one scan makes the weights), and holds later for most seeds. The product of
// 50 beams gives one particle of the uniform draw nearly all the weight, so the cloud collapses
// at once, right or wrong, and the covariance and best weight alone cannot tell which (the
// default rule holds on a wrong pose in most of these seeds, docs/localization.md). The fit
// bound can: with localized_min_fit 0.8 the rule, where it holds, holds on the right pose.
TEST(AmclConfidence, GlobalLocalizationIsLocalizedOnlyLaterForMostSeeds) {
  const int seeds = 8;
  int localized = 0, right = 0, fit_localized = 0, fit_right = 0;
  for (int seed = 1; seed <= seeds; ++seed) {
    const std::vector<std::string> sets = {"seed=" + std::to_string(seed),
                                           "robots.solo.amcl.global_localization=true"};
    const Localizing l = runUntilLocalized(loadShipped("eight_single_amcl", sets), 3000);
    EXPECT_FALSE(l.first_update_localized) << "seed " << seed;
    localized += l.localized_at >= 0.0;
    right += l.localized_at >= 0.0 && l.error_then < 0.3;
    std::vector<std::string> fit_sets = sets;
    fit_sets.push_back("robots.solo.amcl.localized_min_fit=0.8");
    const Localizing f = runUntilLocalized(loadShipped("eight_single_amcl", fit_sets), 3000);
    EXPECT_FALSE(f.first_update_localized) << "seed " << seed;
    if (f.localized_at < 0.0) continue;
    ++fit_localized;
    fit_right += f.error_then < 0.3;
    EXPECT_LT(f.error_then, 0.3) << "seed " << seed << " localized at " << f.localized_at << " s";
  }
  std::printf(
      "global localization in 30 s: default rule %d of %d seeds (%d right), "
      "with the fit bound %d (%d right)\n",
      localized, seeds, right, fit_localized, fit_right);
  EXPECT_GE(localized, 6);
  EXPECT_GE(fit_localized, 5);
}

// A kidnapping: the scans stop fitting the belief, and the recovery signal rises from its
// tracking level, in every seed of an ensemble.
TEST(AmclConfidence, AKidnappingRaisesTheRecoverySignal) {
  const std::uint64_t kidnap = 2000;
  for (int seed = 1; seed <= 4; ++seed) {
    const ScenarioSpec spec =
        loadShipped("eight_single_amcl",
                    {"seed=" + std::to_string(seed), "robots.solo.amcl.recovery_alpha_slow=0.001",
                     "robots.solo.amcl.recovery_alpha_fast=0.1"});
    Simulation sim(spec, builtinControllers());
    double before = 0.0, after = 0.0;
    bool localized_before = false;
    int unlocalized_after = 0;  // ticks
    while (!sim.done() && sim.tick() < kidnap + 500) {
      if (sim.tick() == kidnap) {
        const Pose2 p = sim.truePose(0);
        sim.teleport(0, {p.x - 1.5, p.y, p.theta + 0.5});
      }
      sim.step();
      const PoseConfidence& c = *sim.confidence(0);
      if (sim.tick() > kidnap - 1000 && sim.tick() <= kidnap) {
        before = std::max(before, c.recovery);
        localized_before = c.localized;
      }
      if (sim.tick() > kidnap) {
        after = std::max(after, c.recovery);
        unlocalized_after += !c.localized;
      }
    }
    std::printf(
        "seed %d: recovery signal %.3f before the kidnapping, %.3f after; not localized "
        "%.2f s of the 5 s after\n",
        seed, before, after, unlocalized_after * spec.dt);
    EXPECT_TRUE(localized_before) << "seed " << seed;
    EXPECT_LT(before, 0.15) << "seed " << seed;
    EXPECT_GT(after, 0.2) << "seed " << seed;
    EXPECT_GT(after, 5.0 * before) << "seed " << seed;
  }
}

// Recovery off: the signal is 0 whatever happens.
TEST(AmclConfidence, TheRecoverySignalIsZeroWithRecoveryOff) {
  const RunResult r = runShipped("eight_single_amcl", {"duration=20"});
  const Series* c = r.robots.at(0).find("amcl_confidence");
  ASSERT_NE(c, nullptr);
  ASSERT_GT(c->rows(), 0u);
  for (std::size_t k = 0; k < c->rows(); ++k)
    EXPECT_EQ(c->data[k * kConfidenceCols + kRecoveryCol], 0.0);
}

// --- The localization gate (localization.until_localized) ------------------------------------

const std::string kRecoveryOn[] = {"robots.solo.amcl.recovery_alpha_slow=0.001",
                                   "robots.solo.amcl.recovery_alpha_fast=0.1"};

std::vector<std::string> gatedSolo(int seed, const std::string& gate) {
  return {"seed=" + std::to_string(seed), "robots.solo.localization={kind: amcl, " + gate + "}",
          kRecoveryOn[0], kRecoveryOn[1]};
}

// From a uniform belief the robot turns in place until its estimate is trusted, touches
// nothing meanwhile, and only then follows its path: in every seed of an ensemble.
TEST(LocalizationGate, GlobalLocalizationRotatesInPlaceUntilTrustedThenFollows) {
  int acted = 0;
  for (int seed = 1; seed <= 6; ++seed) {
    std::vector<std::string> sets = gatedSolo(seed, "until_localized: rotate");
    sets.insert(sets.end(), {"robots.solo.amcl.global_localization=true", "duration=40"});
    const ScenarioSpec spec = loadShipped("eight_single_amcl", sets);
    Simulation sim(spec, builtinControllers());
    const Vec2 start = sim.truePose(0).position();
    double turned = 0.0, last = sim.truePose(0).theta, moved_while_gated = 0.0;
    std::uint64_t acting_at = 0;
    while (!sim.done()) {
      sim.step();
      const Pose2 p = sim.truePose(0);
      if (acting_at == 0 && sim.acting(0)) acting_at = sim.tick();
      if (acting_at != 0) continue;
      moved_while_gated = std::max(moved_while_gated, (p.position() - start).norm());
      turned += std::abs(wrapAngle(p.theta - last));
      last = p.theta;
    }
    const RunResult r = sim.takeResult();
    std::printf("seed %d: acting at %.2f s after turning %.2f rad, %llu ticks\n", seed,
                static_cast<double>(acting_at) * spec.dt, turned,
                static_cast<unsigned long long>(sim.tick()));
    EXPECT_LT(moved_while_gated, 0.05) << "seed " << seed;  // turning in place only
    EXPECT_EQ(metric(r, "solo", "contacts_unlocalized"), 0.0) << "seed " << seed;
    if (acting_at == 0) continue;
    ++acted;
    EXPECT_GT(turned, 0.1) << "seed " << seed;
    EXPECT_DOUBLE_EQ(metric(r, "solo", "time_to_act"),
                     static_cast<double>(acting_at - 1) * spec.dt);
    EXPECT_GE(metric(r, "solo", "time_to_act"), metric(r, "solo", "time_to_localize"));
    EXPECT_GT(metric(r, "solo", "distance_travelled"), 1.0) << "seed " << seed;
    const Series* gate = r.robots.at(0).find("localized");
    ASSERT_NE(gate, nullptr);
    ASSERT_GE(gate->rows(), 2u);
    EXPECT_EQ(gate->data.front(), 1.0);  // localizing at tick 0
    EXPECT_EQ(gate->data[(gate->rows() - 1) * gate->cols], 0.0) << "seed " << seed;  // acting
  }
  EXPECT_GE(acted, 5);
}

// Stop holds the robot still until trusted, AMCL updating on every scan without motion (nav2's
// request_nomotion_update); the start's belief is wide.
TEST(LocalizationGate, StopHoldsTheRobotWhereItIsUntilTrusted) {
  for (int seed = 1; seed <= 3; ++seed) {
    std::vector<std::string> sets = gatedSolo(seed, "until_localized: stop");
    sets.insert(sets.end(), {"robots.solo.amcl.initial_cov=[0.04, 0.04, 0.01]", "duration=10"});
    const ScenarioSpec spec = loadShipped("eight_single_amcl", sets);
    Simulation sim(spec, builtinControllers());
    const Pose2 start = sim.truePose(0);
    while (!sim.done() && !sim.acting(0)) {
      sim.step();
      if (!sim.acting(0)) {
        EXPECT_LT((sim.truePose(0).position() - start.position()).norm(), 1e-4);
        EXPECT_LT(std::abs(wrapAngle(sim.truePose(0).theta - start.theta)), 1e-4);
      }
    }
    EXPECT_TRUE(sim.acting(0)) << "seed " << seed;
    EXPECT_GT(sim.tick(), 8u) << "seed " << seed;  // several scans, every 4 ticks
    EXPECT_LT(positionError(sim, 0), 0.1) << "seed " << seed;
  }
}

// Explore drives slowly and turns away from laser returns while it localizes: it moves (unlike
// rotate), touches nothing, and acts once trusted; in every seed of an ensemble.
TEST(LocalizationGate, ExploreWandersWithoutTouchingUntilTrusted) {
  int acted = 0;
  for (int seed = 1; seed <= 4; ++seed) {
    std::vector<std::string> sets =
        gatedSolo(seed, "until_localized: explore, explore_speed: 0.15, explore_clearance: 0.8");
    sets.insert(sets.end(), {"robots.solo.amcl.global_localization=true", "duration=60"});
    const ScenarioSpec spec = loadShipped("eight_single_amcl", sets);
    Simulation sim(spec, builtinControllers());
    const Vec2 start = sim.truePose(0).position();
    double moved_while_gated = 0.0;
    while (!sim.done()) {
      sim.step();
      if (sim.acting(0)) continue;
      moved_while_gated = std::max(moved_while_gated, (sim.truePose(0).position() - start).norm());
      EXPECT_LE(sim.command(0).v, 0.15 + 1e-12) << "seed " << seed;
    }
    const RunResult r = sim.takeResult();
    EXPECT_EQ(metric(r, "solo", "contacts_unlocalized"), 0.0) << "seed " << seed;
    // Held long enough to drive somewhere, it did (rotate would have stayed put).
    if (metric(r, "solo", "time_to_act") > 5.0) {
      EXPECT_GT(moved_while_gated, 0.2) << "seed " << seed;
    }
    acted += std::isfinite(metric(r, "solo", "time_to_act"));
  }
  EXPECT_GE(acted, 3);
}

// A kidnapping while acting: the recovery signal closes the gate, the robot stops driving its
// path and turns in place until it trusts its estimate again, then goes on; in every seed.
TEST(LocalizationGate, AKidnappedRobotStopsActingUntilItTrustsItsEstimateAgain) {
  const std::uint64_t kidnap = 2000;
  int recovered = 0;
  const int seeds = 6;
  for (int seed = 1; seed <= seeds; ++seed) {
    std::vector<std::string> sets = gatedSolo(seed, "until_localized: rotate");
    sets.push_back("duration=80");
    const ScenarioSpec spec = loadShipped("eight_single_amcl", sets);
    Simulation sim(spec, builtinControllers());
    Vec2 held_at;
    bool held = false;
    double moved_while_held = 0.0, error_on_release = -1.0;
    while (!sim.done()) {
      if (sim.tick() == kidnap) {
        const Pose2 p = sim.truePose(0);
        sim.teleport(0, {p.x - 1.5, p.y, p.theta + 0.5});
      }
      sim.step();
      // A good initial pose is trusted within the first updates, long before the kidnapping.
      if (sim.tick() == kidnap) {
        ASSERT_TRUE(sim.acting(0)) << "seed " << seed;
      }
      if (sim.tick() <= kidnap) continue;
      if (!sim.acting(0)) {
        if (!held) held_at = sim.truePose(0).position();
        held = true;
        moved_while_held =
            std::max(moved_while_held, (sim.truePose(0).position() - held_at).norm());
      } else if (held && error_on_release < 0.0) {
        error_on_release = positionError(sim, 0);
      }
    }
    const RunResult r = sim.takeResult();
    EXPECT_TRUE(held) << "seed " << seed << ": the kidnapping was not detected";
    EXPECT_GE(metric(r, "solo", "kidnaps_detected"), 1.0) << "seed " << seed;
    // Braking from 0.3 m/s at the wheels' acceleration limit, then turning in place only.
    EXPECT_LT(moved_while_held, 0.15) << "seed " << seed;
    EXPECT_EQ(metric(r, "solo", "contacts_unlocalized"), 0.0) << "seed " << seed;
    const double relocalize = metric(r, "solo", "time_to_relocalize");
    std::printf("seed %d: kidnapping detected, acting again after %.2f s, %.3f m off then\n", seed,
                relocalize, error_on_release);
    if (error_on_release < 0.0) continue;
    recovered += error_on_release < 0.2;
  }
  EXPECT_GE(recovered, seeds - 1);
}

// A formation does not start on a lost robot: the leader (on AMCL with a good initial pose,
// no gate) waits until its globally localizing follower is trusted, heard over the network.
TEST(LocalizationGate, AFormationStartsOnlyOnceItsLostFollowerIsLocalized) {
  for (int seed = 1; seed <= 3; ++seed) {
    const ScenarioSpec spec = loadShipped(
        "eight_distance_amcl",
        {"seed=" + std::to_string(seed),
         "robots.follower.localization={kind: amcl, until_localized: rotate, watch_kidnapping: "
         "false}",
         "robots.follower.amcl.global_localization=true", "duration=60"});
    Simulation sim(spec, builtinControllers());
    const std::size_t leader = static_cast<std::size_t>(spec.robotIndex("leader"));
    const std::size_t follower = static_cast<std::size_t>(spec.robotIndex("follower"));
    const Vec2 leader_start = sim.truePose(leader).position();
    std::uint64_t follower_ready = 0, leader_moves = 0;
    while (!sim.done() && leader_moves == 0) {
      sim.step();
      if (follower_ready == 0 && sim.acting(follower)) follower_ready = sim.tick();
      if ((sim.truePose(leader).position() - leader_start).norm() > 1e-3) leader_moves = sim.tick();
      if (follower_ready == 0) {
        EXPECT_FALSE(sim.acting(leader)) << "seed " << seed;
      }
    }
    ASSERT_GT(follower_ready, 0u) << "seed " << seed;
    EXPECT_GE(leader_moves, follower_ready) << "seed " << seed;
  }
}

}  // namespace
}  // namespace formsim
