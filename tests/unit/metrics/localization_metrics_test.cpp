// Localisation error: counted from the first tick within 10 cm, rms / max / nearest-rank p95.
#include "metrics/localization_metrics.hpp"

#include <gtest/gtest.h>

#include <cmath>
#include <limits>

#include "metrics/percentile.hpp"

namespace formsim {
namespace {

// A tick whose estimate and truth do not move over the step.
void add(LocalizationMetrics& m, const Pose2& estimate, const Pose2& truth,
         bool localized = false) {
  m.add(estimate, truth, estimate, truth, localized);
}

TEST(LocalizationMetrics, CountsFromTheFirstTickWithinTenCentimetres) {
  LocalizationMetrics m;
  const Pose2 truth{0.0, 0.0, 0.0};
  add(m, {0.5, 0.0, 0.0}, truth);  // 0.5 m: still converging, not counted
  add(m, {0.0, 0.2, 0.0}, truth);
  EXPECT_FALSE(m.converged());
  MetricMap out;
  m.write(out, true);
  // Never converged is a failure with a value, not a NaN that a mean would drop.
  EXPECT_EQ(out.at("localization_error_rms"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.at("localization_error_p95"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.at("heading_error_rms"), std::numeric_limits<double>::infinity());
  // The whole run counts both ticks; the localized part is empty.
  EXPECT_DOUBLE_EQ(out.at("localization_error_max_whole"), 0.5);
  EXPECT_DOUBLE_EQ(out.at("localization_error_rms_whole"), std::sqrt((0.25 + 0.04) / 2.0));
  EXPECT_EQ(out.at("localization_error_rms_localized"), std::numeric_limits<double>::infinity());
  EXPECT_DOUBLE_EQ(out.at("localization_error_final"), 0.2);

  add(m, {0.1, 0.0, 0.0}, truth);  // exactly 10 cm converges
  EXPECT_TRUE(m.converged());
  add(m, {0.3, 0.0, 0.0}, truth);  // once converged, large errors count too
  out.clear();
  m.write(out, true);
  EXPECT_DOUBLE_EQ(out.at("localization_error_max"), 0.3);
  EXPECT_DOUBLE_EQ(out.at("localization_error_rms"), std::sqrt((0.01 + 0.09) / 2.0));
}

TEST(LocalizationMetrics, JustOverTenCentimetresDoesNotConverge) {
  LocalizationMetrics m;
  add(m, {0.1000001, 0.0, 0.0}, {});
  EXPECT_FALSE(m.converged());
}

TEST(LocalizationMetrics, RmsMaxP95AndHeading) {
  LocalizationMetrics m;
  // Errors 0.01 .. 0.20 m, heading error 0.1 rad each, against the truth at (1, 2).
  for (int k = 1; k <= 20; ++k) add(m, {1.0 + 0.01 * k, 2.0, 0.1}, {1.0, 2.0, 0.0});
  MetricMap out;
  m.write(out, true);
  double sq = 0.0;
  for (int k = 1; k <= 20; ++k) {
    const double e = (Vec2(1.0 + 0.01 * k, 2.0) - Vec2(1.0, 2.0)).norm();
    sq += e * e;
  }
  EXPECT_DOUBLE_EQ(out.at("localization_error_rms"), std::sqrt(sq / 20.0));
  EXPECT_NEAR(out.at("localization_error_max"), 0.20, 1e-12);
  // Nearest rank: ceil(0.95 * 20) = 19th smallest.
  EXPECT_NEAR(out.at("localization_error_p95"), 0.19, 1e-12);
  EXPECT_NEAR(out.at("heading_error_rms"), 0.1, 1e-12);
}

TEST(LocalizationMetrics, HeadingErrorIsWrapped) {
  LocalizationMetrics m;
  add(m, {0.0, 0.0, 3.1}, {0.0, 0.0, -3.1});  // 6.2 rad apart is -0.083 rad
  MetricMap out;
  m.write(out, true);
  EXPECT_NEAR(out.at("heading_error_rms"), 2.0 * M_PI - 6.2, 1e-12);
}

// The localized part is the ticks the localizer's rule held, wherever they fall; the final
// errors are the end of the last tick's, after its step.
TEST(LocalizationMetrics, LocalizedPartAndFinalErrors) {
  LocalizationMetrics m;
  add(m, {0.05, 0.0, 0.0}, {}, false);
  add(m, {0.30, 0.0, 0.0}, {}, true);  // the rule held on a wrong pose: it counts
  add(m, {0.10, 0.0, 0.0}, {}, true);
  m.add({0.0, 0.0, 0.0}, {}, {0.0, 0.4, 0.0}, {0.0, 0.1, -0.2}, false);
  MetricMap out;
  m.write(out, true);
  EXPECT_DOUBLE_EQ(out.at("localization_error_max_localized"), 0.30);
  EXPECT_DOUBLE_EQ(out.at("localization_error_rms_localized"), std::sqrt((0.09 + 0.01) / 2.0));
  EXPECT_DOUBLE_EQ(out.at("localization_error_max_whole"), 0.30);
  EXPECT_NEAR(out.at("localization_error_final"), 0.3, 1e-12);
  EXPECT_NEAR(out.at("heading_error_final"), 0.2, 1e-12);
  // A localizer that does not judge itself has no localized part.
  out.clear();
  m.write(out, false);
  EXPECT_EQ(out.count("localization_error_rms_localized"), 0U);
  EXPECT_EQ(out.count("localization_error_rms_whole"), 1U);
}

// The gate's metrics: first act, each kidnapping detected and the longest relocalization, and
// contacts only while the gate held the robot unlocalized.
TEST(GateMetrics, TimesActingKidnappingsAndContactsWhileLost) {
  GateMetrics m;
  m.add(1, 0.0, 1);  // localizing, touches something
  m.add(2, 0.1, 1);  // localized, waiting for the formation: standing, not counted
  m.add(0, 0.2, 5);  // acting: its contacts are the controller's
  m.add(3, 1.0, 1);  // kidnapped
  m.add(3, 1.5, 0);
  m.add(0, 3.0, 0);  // 2 s to relocalize
  m.add(3, 4.0, 0);
  m.add(0, 4.5, 0);
  MetricMap out;
  m.write(out);
  EXPECT_DOUBLE_EQ(out.at("time_to_act"), 0.2);
  EXPECT_EQ(out.at("kidnaps_detected"), 2.0);
  EXPECT_DOUBLE_EQ(out.at("time_to_relocalize"), 2.0);
  EXPECT_EQ(out.at("contacts_unlocalized"), 2.0);
  m.add(3, 5.0, 0);  // a kidnapping the run ends in
  out.clear();
  m.write(out);
  EXPECT_EQ(out.at("time_to_relocalize"), std::numeric_limits<double>::infinity());
  GateMetrics never;
  never.add(1, 0.0, 0);
  out.clear();
  never.write(out);
  EXPECT_EQ(out.at("time_to_act"), std::numeric_limits<double>::infinity());
  EXPECT_EQ(out.at("time_to_relocalize"), 0.0);
}

TEST(Percentile, NearestRank) {
  EXPECT_TRUE(std::isnan(nearestRankPercentile({}, 0.95)));
  EXPECT_EQ(nearestRankPercentile({3.0}, 0.95), 3.0);
  EXPECT_EQ(nearestRankPercentile({5.0, 1.0, 4.0, 2.0, 3.0}, 0.5), 3.0);  // ceil(2.5) = 3rd
  EXPECT_EQ(nearestRankPercentile({5.0, 1.0, 4.0, 2.0, 3.0}, 0.95), 5.0);
  EXPECT_EQ(nearestRankPercentile({5.0, 1.0, 4.0, 2.0, 3.0}, 0.2), 1.0);
}

// time_to_localize is the start of the first localized tick; the fraction counts every tick.
TEST(LocalizedTime, TimesTheFirstLocalizedTickAndCountsTheFraction) {
  LocalizedTime m;
  m.add(false, 0.0);
  m.add(false, 0.01);
  m.add(true, 0.02);
  m.add(false, 0.03);  // lost again: the time stays the first, the fraction counts it out
  MetricMap out;
  m.write(out);
  EXPECT_DOUBLE_EQ(out.at("time_to_localize"), 0.02);
  EXPECT_DOUBLE_EQ(out.at("localized_fraction"), 0.25);
}

// A robot that never localizes: a defined value that no mean can hide, not a NaN.
TEST(LocalizedTime, NeverLocalizedIsInfinitelyLateAndZeroOfTheRun) {
  LocalizedTime m;
  for (int k = 0; k < 10; ++k) m.add(false, 0.01 * k);
  MetricMap out;
  m.write(out);
  EXPECT_TRUE(std::isinf(out.at("time_to_localize")));
  EXPECT_GT(out.at("time_to_localize"), 0.0);
  EXPECT_EQ(out.at("localized_fraction"), 0.0);
  MetricMap empty;
  LocalizedTime{}.write(empty);
  EXPECT_EQ(empty.at("localized_fraction"), 0.0);
}

}  // namespace
}  // namespace formsim
