// The record phase: it sees a tick only through const views (checked at compile time), and the
// recorder samples every record_every ticks but keeps every scan.
#include <gtest/gtest.h>

#include <span>
#include <string>
#include <type_traits>
#include <utility>
#include <vector>

#include "metrics/run_metrics.hpp"
#include "metrics/tick_view.hpp"
#include "sim/recorder.hpp"

namespace formsim {
namespace {

// Whatever records or measures a tick takes it as const TickView& ...
static_assert(std::is_same_v<decltype(&RunMetrics::add), void (RunMetrics::*)(const TickView&)>);
static_assert(
    std::is_same_v<decltype(&Recorder::add), void (Recorder::*)(const TickView&, const RunMetrics&,
                                                                std::span<const ParticleCloud>)>);
// ... and a TickView reaches the run's state only through spans of const: its robots and a
// robot's scan cannot be written through it, even from a non-const copy.
template <class T>
constexpr bool kWritable = std::is_assignable_v<T, std::remove_reference_t<T>>;
static_assert(!kWritable<decltype(std::declval<TickView&>().robots[0])>);
static_assert(!kWritable<decltype((std::declval<TickView&>().robots[0].truth))>);
static_assert(!kWritable<decltype(std::declval<RobotTick&>().readings[0])>);
static_assert(!kWritable<decltype(std::declval<Reading&>().values[0])>);
static_assert(std::is_same_v<decltype(TickView::robots), std::span<const RobotTick>>);
// The particle clouds too are read through spans of const: recording cannot touch the filter.
static_assert(!kWritable<decltype((std::declval<ParticleCloud&>().particles[0].pose))>);

TEST(RecordView, TheConstChecksBite) {
  // The same trait on a mutable span is writable: the static_asserts above can fail.
  EXPECT_TRUE(kWritable<decltype(std::declval<std::span<RobotTick>&>()[0])>);
}

struct Fixture {
  RunMetrics metrics{std::vector<RobotMetricsSetup>(1), -1.0};
  std::vector<double> ranges{1.0, 2.0, 3.0};
  std::vector<Reading> readings{{"scan", ranges}};
  std::vector<RobotTick> robots = std::vector<RobotTick>(1);

  // Robot 0 at 0.1 m per tick along x, with a scan in every tick.
  TickView tick(std::uint64_t k) {
    RobotTick& r = robots[0];
    r.truth_before = r.truth;
    r.truth = {0.1 * static_cast<double>(k + 1), 0.0, 0.0};
    r.estimate = r.odom = r.truth_before;
    r.cmd = {0.5, 0.0};
    r.readings = readings;
    return {k, 0.01, 0.01 * static_cast<double>(k + 1), robots};
  }
};

TEST(Recorder, SamplesEveryRecordEveryTicksButKeepsEveryScan) {
  Fixture f;
  Recorder rec({RobotRecordSetup{false, {"scan"}, false, {1}}}, 2);
  for (std::uint64_t k = 0; k < 6; ++k) {
    const TickView v = f.tick(k);
    f.metrics.add(v);
    rec.add(v, f.metrics);
  }
  ASSERT_EQ(rec.time().size(), 3u);  // after ticks 1, 3, 5
  EXPECT_DOUBLE_EQ(rec.time()[0], 0.02);
  EXPECT_DOUBLE_EQ(rec.time()[2], 0.06);
  RobotResult rr;
  rec.write(0, rr);
  ASSERT_EQ(rr.series.size(), 6u);  // truth, odom, estimate, cmd, scan, scan_time
  const char* names[] = {"truth", "odom", "estimate", "cmd", "scan", "scan_time"};
  for (std::size_t i = 0; i < rr.series.size(); ++i) EXPECT_EQ(rr.series[i].name, names[i]);
  const Series& truth = *rr.find("truth");
  ASSERT_EQ(truth.rows(), 3u);
  EXPECT_DOUBLE_EQ(truth.data[0], 0.2);  // the pose after tick 1's physics step
  EXPECT_EQ(rr.find("scan")->rows(), 6u);
  EXPECT_EQ(rr.find("scan")->cols, 3u);
  EXPECT_DOUBLE_EQ(rr.find("scan_time")->data[5], 0.05);  // a scan is stamped at its own tick
}

TEST(Recorder, AKeptReadingNeverTakenStillHasItsSeries) {
  Fixture f;
  f.readings.clear();
  Recorder rec({RobotRecordSetup{true, {"scan"}, false, {1}}}, 1);
  const TickView v = f.tick(0);
  f.metrics.add(v);
  rec.add(v, f.metrics);
  RobotResult rr;
  rec.write(0, rr);
  ASSERT_EQ(rr.series.size(), 7u);  // the four, particles, scan, scan_time
  EXPECT_EQ(rr.series[4].name, "particles");
  EXPECT_EQ(rr.find("scan")->rows(), 0u);
  EXPECT_EQ(rr.find("scan_time")->rows(), 0u);
}

TEST(Recorder, OptionalSeriesOnlyWhenSetUp) {
  Fixture f;
  Recorder rec({RobotRecordSetup{}}, 1);
  const TickView v = f.tick(0);
  f.metrics.add(v);
  rec.add(v, f.metrics);
  RobotResult rr;
  rec.write(0, rr);
  EXPECT_EQ(rr.series.size(), 4u);
  EXPECT_EQ(rr.find("scan"), nullptr);
  EXPECT_EQ(rr.find("localization_error"), nullptr);  // not localized: the estimate is the truth
  EXPECT_EQ(rr.find("particles"), nullptr);
}

// Three particles, weights 0.5, 0.25, 0.25, moved 0.1 m ahead (robot frame) since the filter
// update: kept every 3rd tick at the end of the tick, carried by the motion.
TEST(Recorder, KeepsParticleCloudsOnTheirOwnPeriodCarriedToTheRecordsInstant) {
  Fixture f;
  RobotRecordSetup setup;
  setup.particle_every = 3;
  setup.max_particles = 3;
  Recorder rec({setup}, 2);
  rec.reserve(10, {0});
  const std::vector<Particle> particles = {
      {{1.0, 2.0, 0.0}, 0.5}, {{0.0, 0.0, 1.5707963267948966}, 0.25}, {{-1.0, 0.0, 0.0}, 0.25}};
  std::vector<ParticleCloud> clouds = {{particles, {0.1, 0.0, 0.0}}};
  for (std::uint64_t k = 0; k < 10; ++k) {
    const TickView v = f.tick(k);
    f.metrics.add(v);
    // The count changes (KLD): two particles from tick 5 on.
    if (k == 5) clouds[0].particles = std::span(particles).first(2);
    rec.add(v, f.metrics, clouds);
  }
  RobotResult rr;
  rec.write(0, rr);
  ASSERT_TRUE(rr.particle_clouds);
  const ParticleClouds& c = *rr.particle_clouds;
  ASSERT_EQ(c.samples(), 3u);  // after ticks 2, 5, 8
  EXPECT_DOUBLE_EQ(c.time[0], 0.03);
  EXPECT_DOUBLE_EQ(c.time[2], 0.09);
  EXPECT_EQ(c.offset, (std::vector<std::uint64_t>{0, 3, 5, 7}));
  ASSERT_EQ(c.pose.size(), 21u);
  ASSERT_EQ(c.weight.size(), 7u);
  EXPECT_FLOAT_EQ(c.pose[0], 1.1f);  // x + 0.1 along heading 0
  EXPECT_FLOAT_EQ(c.pose[1], 2.0f);
  EXPECT_NEAR(c.pose[3], 0.0f, 1e-7);  // heading pi/2: 0.1 m along y
  EXPECT_FLOAT_EQ(c.pose[4], 0.1f);
  EXPECT_FLOAT_EQ(c.pose[5], 1.5707963f);
  EXPECT_FLOAT_EQ(c.weight[0], 0.5f);
  EXPECT_FLOAT_EQ(c.weight[2], 0.25f);
  EXPECT_FLOAT_EQ(c.weight[4], 0.25f);  // the second cloud's second particle
  // Nothing else changed: no events, the usual four series.
  EXPECT_FALSE(rr.contact_time);
  EXPECT_FALSE(rr.waiting);
  EXPECT_EQ(rr.series.size(), 4u);
}

TEST(Recorder, KeepsEveryContactBeginAndTheWaitingFlagOfEachRecord) {
  Fixture f;
  RobotRecordSetup setup;
  setup.events = true;
  Recorder rec({setup}, 2);
  for (std::uint64_t k = 0; k < 6; ++k) {
    f.robots[0].contacts_begun = k == 2 ? 2 : (k == 4 ? 1 : 0);
    f.robots[0].waiting = k == 3;
    const TickView v = f.tick(k);
    f.metrics.add(v);
    rec.add(v, f.metrics);
  }
  RobotResult rr;
  rec.write(0, rr);
  ASSERT_TRUE(rr.contact_time && rr.waiting);
  EXPECT_EQ(*rr.contact_time, (std::vector<double>{0.03, 0.03, 0.05}));
  EXPECT_EQ(*rr.waiting, (std::vector<std::uint8_t>{0, 1, 0}));  // records after ticks 1, 3, 5
  EXPECT_FALSE(rr.particle_clouds);
}

// The hash covers the opt-in series only when they are present, after everything else: a run
// that keeps none hashes as before they existed.
TEST(RunResultHash, OptInSeriesCountOnlyWhenPresent) {
  RunResult r;
  r.time = {0.01, 0.02};
  r.robots.resize(1);
  r.robots[0].name = "a";
  r.robots[0].series.push_back({"truth", 1, {1.0, 2.0}});
  const std::uint64_t plain = r.hash();
  r.robots[0].waiting = std::vector<std::uint8_t>{0, 0};
  const std::uint64_t with_waiting = r.hash();
  EXPECT_NE(with_waiting, plain);
  (*r.robots[0].waiting)[1] = 1;
  EXPECT_NE(r.hash(), with_waiting);
  r.robots[0].waiting.reset();
  r.robots[0].particle_clouds = ParticleClouds{{0.01}, {0, 1}, {0.f, 0.f, 0.f}, {1.f}};
  const std::uint64_t with_cloud = r.hash();
  EXPECT_NE(with_cloud, plain);
  r.robots[0].particle_clouds->pose[0] = 0.5f;
  EXPECT_NE(r.hash(), with_cloud);
  r.robots[0].particle_clouds.reset();
  EXPECT_EQ(r.hash(), plain);
}

// Derived series are functions of hashed ones: adding one, or changing its values, leaves the
// hash (and so the golden hash and the baselines) where it was; the same series not marked
// derived is hashed.
TEST(RunResultHash, DerivedSeriesAreLeftOut) {
  RunResult r;
  r.time = {0.01, 0.02};
  r.robots.resize(1);
  r.robots[0].name = "a";
  r.robots[0].series.push_back({"truth", 1, {1.0, 2.0}});
  const std::uint64_t plain = r.hash();
  r.robots[0].series.push_back({"localization_error", 1, {0.1, 0.2}, true});
  EXPECT_EQ(r.hash(), plain);
  r.robots[0].series.back().data[1] = 7.0;
  EXPECT_EQ(r.hash(), plain);
  r.robots[0].series.back().derived = false;
  EXPECT_NE(r.hash(), plain);
}

// A localized robot's derived series sit after the hashed ones and are marked derived.
TEST(Recorder, DerivedSeriesFollowTheHashedOnesAndAreMarked) {
  Fixture f;
  RobotRecordSetup localized;
  localized.localized = true;
  Recorder rec({localized}, 1);
  for (std::uint64_t k = 0; k < 3; ++k) {
    const TickView v = f.tick(k);
    f.metrics.add(v);
    rec.add(v, f.metrics);
  }
  RobotResult rr;
  rec.write(0, rr);
  std::vector<std::string> names;
  for (const Series& s : rr.series) names.push_back(s.name + (s.derived ? "*" : ""));
  EXPECT_EQ(names, (std::vector<std::string>{"truth", "odom", "estimate", "cmd",
                                             "localization_error*", "heading_error*"}));
  // The fixture leaves the estimate after the step at the origin: the error is the truth's x.
  EXPECT_EQ(rr.find("localization_error")->data, (std::vector<double>{0.1, 0.2, 0.1 * 3}));
}

}  // namespace
}  // namespace formsim
