// The opt-in series a replay viewer reads (amcl.record_particles, record.events), checked by
// simulation: recording them changes nothing else, and what they hold is physically right.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>

#include "scenario_runs.hpp"
#include "sim/series_catalog.hpp"

namespace formsim {
namespace {

using testing_support::loadShipped;
using testing_support::metric;
using testing_support::runShipped;

const std::vector<std::string> kParticles25Hz = {"robots.leader.amcl.record_particles=25",
                                                 "robots.follower.amcl.record_particles=25"};

// Every series, metric and attribute of `a` equals `b`'s, bit for bit.
void expectSameRun(const RunResult& a, const RunResult& b) {
  ASSERT_EQ(a.time, b.time);
  EXPECT_EQ(a.ticks, b.ticks);
  EXPECT_EQ(a.end_reason, b.end_reason);
  ASSERT_EQ(a.robots.size(), b.robots.size());
  for (std::size_t i = 0; i < a.robots.size(); ++i) {
    const RobotResult &x = a.robots[i], &y = b.robots[i];
    ASSERT_EQ(x.series.size(), y.series.size()) << x.name;
    for (std::size_t s = 0; s < x.series.size(); ++s) {
      EXPECT_EQ(x.series[s].name, y.series[s].name);
      EXPECT_EQ(x.series[s].data, y.series[s].data) << x.name << " " << x.series[s].name;
    }
    EXPECT_EQ(x.metrics, y.metrics) << x.name;
    EXPECT_EQ(x.attrs, y.attrs);
    EXPECT_EQ(x.number_attrs, y.number_attrs);
  }
}

// The opt-in series stripped: what a run without the keys holds.
RunResult withoutOptIns(RunResult r) {
  for (RobotResult& robot : r.robots) {
    robot.particle_clouds.reset();
    robot.contact_time.reset();
    robot.waiting.reset();
  }
  return r;
}

TEST(Recording, ParticleCloudsAt25HzOfTheAmclFormation) {
  const RunResult plain = runShipped("eight_offset_amcl");
  const RunResult with = runShipped("eight_offset_amcl", kParticles25Hz);
  // Recording draws nothing and changes nothing: every other series is bit-identical, and
  // without the clouds the run hashes as the run without the key.
  expectSameRun(with, plain);
  EXPECT_EQ(withoutOptIns(with).hash(), plain.hash());
  EXPECT_NE(with.hash(), plain.hash());
  for (const RobotResult& r : plain.robots) EXPECT_FALSE(r.particle_clouds) << r.name;

  const ScenarioSpec spec = loadShipped("eight_offset_amcl");
  const std::uint64_t every = 4;  // 100 Hz physics / 25 Hz
  for (const RobotResult& r : with.robots) {
    SCOPED_TRACE(r.name);
    ASSERT_TRUE(r.particle_clouds);
    const ParticleClouds& c = *r.particle_clouds;
    // One cloud every 4 ticks, at the end of ticks 3, 7, ...: the instants of /time (record
    // every tick here), so the k-th cloud sits at /time[4k + 3].
    ASSERT_EQ(c.samples(), with.ticks / every);
    ASSERT_GT(c.samples(), 1000u);
    for (std::size_t k = 0; k < c.samples(); ++k) ASSERT_EQ(c.time[k], with.time[4 * k + 3]) << k;
    // Offsets: from 0, each cloud within [min_particles, max_particles], to the last row.
    ASSERT_EQ(c.offset.size(), c.samples() + 1);
    EXPECT_EQ(c.offset.front(), 0u);
    EXPECT_EQ(c.offset.back(), c.weight.size());
    EXPECT_EQ(c.pose.size(), 3 * c.weight.size());
    const AmclParams& amcl = spec.robots[spec.robotIndex(r.name)].amcl->params;
    const Series& truth = *r.find("truth");
    double worst_after_10s = 0.0;
    for (std::size_t k = 0; k < c.samples(); ++k) {
      const std::uint64_t n = c.offset[k + 1] - c.offset[k];
      ASSERT_GE(n, static_cast<std::uint64_t>(amcl.min_particles)) << k;
      ASSERT_LE(n, static_cast<std::uint64_t>(amcl.max_particles)) << k;
      // The filter keeps its weights normalised.
      double sum = 0.0, mx = 0.0, my = 0.0;
      for (std::uint64_t j = c.offset[k]; j < c.offset[k + 1]; ++j) {
        sum += c.weight[j];
        mx += c.weight[j] * c.pose[3 * j];
        my += c.weight[j] * c.pose[3 * j + 1];
      }
      ASSERT_NEAR(sum, 1.0, 1e-4) << k;
      // After convergence the cloud's weighted mean is near the true pose of that instant.
      const std::size_t row = 4 * k + 3;
      const double err =
          std::hypot(mx / sum - truth.data[3 * row], my / sum - truth.data[3 * row + 1]);
      if (c.time[k] > 10.0) worst_after_10s = std::max(worst_after_10s, err);
    }
    EXPECT_LT(worst_after_10s, 0.2);
    EXPECT_GT(worst_after_10s, 0.0);
  }
}

// The robot at the origin corner of the Eight: its follower waits at the safety rules and both
// touch (collisions 4, wait_time 2.31 s at the time of writing).
TEST(Recording, ContactBeginsAndWaitingFlagsMatchTheMetrics) {
  const RunResult plain = runShipped("eight_offset_origin");
  const RunResult with = runShipped("eight_offset_origin", {"record.events=true"});
  expectSameRun(with, plain);
  EXPECT_EQ(withoutOptIns(with).hash(), plain.hash());
  for (const RobotResult& r : plain.robots) EXPECT_FALSE(r.contact_time || r.waiting) << r.name;
  const ScenarioSpec spec = loadShipped("eight_offset_origin");
  ASSERT_EQ(spec.record_every, 1);
  double contacts = 0.0, waited = 0.0;
  for (const RobotResult& r : with.robots) {
    SCOPED_TRACE(r.name);
    ASSERT_TRUE(r.contact_time && r.waiting);
    const std::vector<double>& times = *r.contact_time;
    EXPECT_EQ(static_cast<double>(times.size()), metric(with, r.name, "collisions"));
    EXPECT_TRUE(std::is_sorted(times.begin(), times.end()));
    for (double t : times) {
      EXPECT_GT(t, 0.0);
      EXPECT_LE(t, with.time.back());
    }
    contacts += static_cast<double>(times.size());
    ASSERT_EQ(r.waiting->size(), with.time.size());
    const double flagged = std::accumulate(r.waiting->begin(), r.waiting->end(), 0.0);
    if (r.metrics.count("wait_time")) {
      EXPECT_NEAR(flagged * spec.dt, metric(with, r.name, "wait_time"), 1e-9);
      waited += flagged;
    } else {
      EXPECT_EQ(flagged, 0.0);  // a leader never waits
    }
  }
  // The claim is not empty: this run has contacts and waiting.
  EXPECT_GT(contacts, 0.0);
  EXPECT_GT(waited, 0.0);
}

// A scenario without the keys resolves as before they existed (experiment hashes and resume
// checks cover the resolved base scenario); with them, they are in it.
TEST(Recording, TheKeysAppearInTheResolvedScenarioOnlyWhenGiven) {
  const std::string plain = loadShipped("eight_offset_amcl").resolved_yaml;
  EXPECT_EQ(plain.find("record_particles"), std::string::npos);
  EXPECT_EQ(plain.find("events"), std::string::npos);
  const std::string with =
      loadShipped("eight_offset_amcl",
                  {"robots.leader.amcl.record_particles=25", "record.events=true"})
          .resolved_yaml;
  EXPECT_NE(with.find("record_particles: 25"), std::string::npos);
  EXPECT_NE(with.find("events: true"), std::string::npos);
  const ScenarioSpec off =
      loadShipped("eight_offset_amcl", {"robots.leader.amcl.record_particles=0"});
  EXPECT_EQ(off.robots[0].amcl->record_particles_every, 0u);
  const ScenarioSpec slow =
      loadShipped("eight_offset_amcl", {"robots.leader.amcl.record_particles=0.5"});
  EXPECT_EQ(slow.robots[0].amcl->record_particles_every, 200u);
}

// The derived series are what they mean, recomputed here from the recorded poses, and at
// record.every 1 (a record per tick) the formation metrics are exactly their statistics: the
// series and the metrics read one value, so a reader plotting the series sees what was measured.
TEST(Recording, DerivedSeriesAreWhatTheyMeanAndTheMetricsTheirStatistics) {
  // An along-track and an offset follower, both with AMCL (a localisation error that moves).
  for (const char* scenario : {"eight_distance_amcl", "eight_offset_amcl"}) {
    SCOPED_TRACE(scenario);
    const RunResult r = runShipped(scenario, {"duration=15", "record.every=1"});
    ASSERT_EQ(r.time.size(), r.ticks);
    std::size_t followers = 0;
    for (const RobotResult& robot : r.robots) {
      SCOPED_TRACE(robot.name);
      const Series* truth = robot.find("truth");
      const Series* estimate = robot.find("estimate");
      const Series* error = robot.find("localization_error");
      const Series* heading = robot.find("heading_error");
      ASSERT_TRUE(truth && estimate && error && heading);
      EXPECT_TRUE(error->derived && heading->derived);
      EXPECT_FALSE(truth->derived || estimate->derived);
      ASSERT_EQ(error->rows(), r.time.size());
      ASSERT_EQ(heading->rows(), r.time.size());
      double largest = 0.0;
      for (std::size_t k = 0; k < r.time.size(); ++k) {
        const double* t = &truth->data[3 * k];
        const double* e = &estimate->data[3 * k];
        ASSERT_NEAR(error->data[k], std::hypot(e[0] - t[0], e[1] - t[1]), 1e-12) << k;
        // Wrapped: the same angle as the difference, in [-pi, pi).
        const double h = heading->data[k], d = e[2] - t[2];
        ASSERT_GE(h, -std::numbers::pi) << k;
        ASSERT_LT(h, std::numbers::pi) << k;
        ASSERT_NEAR(std::sin(h), std::sin(d), 1e-12) << k;
        ASSERT_NEAR(std::cos(h), std::cos(d), 1e-12) << k;
        largest = std::max(largest, error->data[k]);
      }
      EXPECT_GT(largest, 0.005);  // AMCL's estimate is not the truth: the check above bites

      const auto d_target = robot.number_attrs.find("d_target");
      if (d_target == robot.number_attrs.end()) {
        EXPECT_FALSE(robot.find("target_distance") || robot.find("distance_error"));
        continue;
      }
      ++followers;
      const Series* target = robot.find("formation_target");
      const Series* d = robot.find("formation_distance");
      const Series* to_target = robot.find("target_distance");
      const Series* d_error = robot.find("distance_error");
      ASSERT_TRUE(target && d && to_target && d_error);
      EXPECT_TRUE(to_target->derived && d_error->derived);
      ASSERT_EQ(to_target->rows(), r.time.size());
      ASSERT_EQ(d_error->rows(), r.time.size());
      // (2.12)/(2.13) and (3.5), summed in tick order as a reader of the series would.
      double sum = 0.0, e_sum = 0.0, e_abs = 0.0, e_sq = 0.0;
      for (std::size_t k = 0; k < r.time.size(); ++k) {
        const double* t = &truth->data[3 * k];
        const double* o = &target->data[2 * k];
        ASSERT_NEAR(to_target->data[k], std::hypot(t[0] - o[0], t[1] - o[1]), 1e-12) << k;
        ASSERT_EQ(d_error->data[k], d->data[k] - d_target->second) << k;
        sum += to_target->data[k];
        e_sum += d_error->data[k];
        e_abs += std::abs(d_error->data[k]);
        e_sq += d_error->data[k] * d_error->data[k];
      }
      const double n = static_cast<double>(r.time.size());
      EXPECT_EQ(metric(r, robot.name, "formation_error_sum"), sum);
      EXPECT_EQ(metric(r, robot.name, "formation_error_mean"), sum / n);
      EXPECT_EQ(metric(r, robot.name, "distance_error_mean"), e_sum / n);
      EXPECT_EQ(metric(r, robot.name, "distance_error_abs_mean"), e_abs / n);
      EXPECT_EQ(metric(r, robot.name, "distance_error_rms"), std::sqrt(e_sq / n));
    }
    EXPECT_EQ(followers, 1u);
  }
  // Ground-truth localization: the estimate is the truth, and no error series is kept (as no
  // localisation metric is measured); the follower's formation series are.
  const RunResult truth = runShipped("eight_offset", {"duration=2"});
  for (const RobotResult& robot : truth.robots) {
    EXPECT_FALSE(robot.find("localization_error") || robot.find("heading_error")) << robot.name;
    EXPECT_FALSE(robot.metrics.count("localization_error_rms")) << robot.name;
  }
  EXPECT_TRUE(truth.robots[1].find("target_distance") && truth.robots[1].find("distance_error"));
}

// A file describes itself: every series a run records has its unit and meaning in the catalog
// the run file writer reads (sim/series_catalog.cpp), whichever sensors, filters and gates made
// it. A series the catalog lacks is written bare.
TEST(Recording, EverySeriesARunRecordsIsDescribed) {
  const std::vector<std::pair<const char*, std::vector<std::string>>> runs = {
      {"eight_offset_amcl",
       {"duration=2", "record.events=true", "robots.leader.laser.record=true",
        "robots.leader.amcl.record_particles=25"}},
      {"swap8_barrier", {"duration=2"}},
      {"office20_global", {"duration=2"}},
      {"eight_distance", {"duration=2"}}};
  std::size_t seen = 0;
  for (const auto& [scenario, sets] : runs) {
    const RunResult r = runShipped(scenario, sets);
    for (const RobotResult& robot : r.robots)
      for (const Series& series : robot.series) {
        EXPECT_NE(describeSeries(series.name), nullptr) << scenario << " " << series.name;
        ++seen;
      }
  }
  EXPECT_GT(seen, 40u);
}

}  // namespace
}  // namespace formsim
