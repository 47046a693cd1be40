// The record phase: it sees a tick only through const views (checked at compile time), and the
// recorder samples every record_every ticks but keeps every scan.
#include <gtest/gtest.h>

#include <span>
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
static_assert(std::is_same_v<decltype(&Recorder::add),
                             void (Recorder::*)(const TickView&, const RunMetrics&)>);
// ... and a TickView reaches the run's state only through spans of const: its robots and a
// robot's scan cannot be written through it, even from a non-const copy.
template <class T>
constexpr bool kWritable = std::is_assignable_v<T, std::remove_reference_t<T>>;
static_assert(!kWritable<decltype(std::declval<TickView&>().robots[0])>);
static_assert(!kWritable<decltype((std::declval<TickView&>().robots[0].truth))>);
static_assert(!kWritable<decltype(std::declval<RobotTick&>().readings[0])>);
static_assert(!kWritable<decltype(std::declval<Reading&>().values[0])>);
static_assert(std::is_same_v<decltype(TickView::robots), std::span<const RobotTick>>);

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
  EXPECT_EQ(rr.find("particles"), nullptr);
}

}  // namespace
}  // namespace formsim
