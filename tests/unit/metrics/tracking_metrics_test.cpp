// path_error_p95: the nearest-rank 95th percentile of the same per-tick true-pose path errors
// that path_error_rms and path_error_max summarise.
#include "metrics/tracking_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>

namespace formsim {
namespace {

TEST(TrackingMetrics, PathErrorP95IsTheNearestRankOfTheTrueErrors) {
  const Path line({Vec2(0.0, 0.0), Vec2(100.0, 0.0)});
  TrackingMetrics m(&line);
  // True poses 1..40 cm off the line, in a shuffled order; the seen pose is on the line.
  for (int k = 0; k < 40; ++k) {
    const double off = 0.01 * static_cast<double>((k * 17) % 40 + 1);
    m.add({static_cast<double>(k), 0.0, 0.0}, {static_cast<double>(k), off, 0.0}, {});
  }
  MetricMap out;
  m.write(out, 0.0);
  // ceil(0.95 * 40) = 38th smallest of 0.01 .. 0.40.
  EXPECT_NEAR(out.at("path_error_p95"), 0.38, 1e-12);
  EXPECT_NEAR(out.at("path_error_max"), 0.40, 1e-12);
  EXPECT_LT(out.at("path_error_p95"), out.at("path_error_max"));
  EXPECT_LT(out.at("tracking_error_max"), 1e-12);  // the seen pose: the p95 is of the truth
}

TEST(TrackingMetrics, ASeenPoseThatWasTheLastTruthGetsTheSameErrorAsAnyOther) {
  // With truth localization the pose seen is the last tick's truth, whose projection is
  // reused; the tracking error must be what projecting the seen pose gives, whether or not it
  // matches, and also when a truth repeats elsewhere on the path.
  const Path zigzag({Vec2(0, 0), Vec2(2, 1), Vec2(4, 0), Vec2(6, 1), Vec2(8, 0)});
  TrackingMetrics m(&zigzag);
  RunningStats want;
  Pose2 last{0.3, 0.9, 0.0};
  for (int k = 0; k < 200; ++k) {
    const double t = 0.04 * k;
    const Pose2 truth{t, 0.5 + 0.4 * std::sin(3.0 * t), 0.0};
    const Pose2 seen = k % 3 == 0 ? Pose2{t, -0.2, 0.0} : last;  // every third: elsewhere
    m.add(seen, truth, {});
    want.add(zigzag.project(seen.position()).distance);
    last = truth;
  }
  MetricMap out;
  m.write(out, 0.0);
  EXPECT_EQ(out.at("tracking_error_rms"), want.rms());
  EXPECT_EQ(out.at("tracking_error_max"), want.max());
}

TEST(TrackingMetrics, PathErrorP95IsNaNWithoutSamplesAndAbsentWithoutAPath) {
  const Path line({Vec2(0.0, 0.0), Vec2(1.0, 0.0)});
  MetricMap out;
  TrackingMetrics(&line).write(out, 0.0);
  EXPECT_TRUE(std::isnan(out.at("path_error_p95")));
  out.clear();
  TrackingMetrics(nullptr).write(out, 0.0);
  EXPECT_EQ(out.count("path_error_p95"), 0u);
}

}  // namespace
}  // namespace formsim
